# cmake -DINPUT=docs/openapi.yaml -DTEMPLATE=....cpp.in -DOUTPUT=....cpp -P embed_openapi.cmake
# Compiles the API description into the server (GET /api/openapi.yaml), so a
# binary always serves the document of its own routes. Run at build time, so
# an edit to the document rebuilds one file without a reconfigure.
file(READ "${INPUT}" SODA_OPENAPI_YAML)
if(SODA_OPENAPI_YAML MATCHES "\\)soda_yaml\"")
  message(FATAL_ERROR "${INPUT} contains the raw string's delimiter")
endif()
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
