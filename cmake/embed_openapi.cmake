# cmake -DINPUT=docs/openapi.yaml -DTEMPLATE=....cpp.in -DOUTPUT=....cpp -P embed_openapi.cmake
# Compiles the API description into the server (GET /api/openapi.yaml), so a
# binary always serves the document of its own routes. Run at build time, so
# an edit to the document rebuilds one file without a reconfigure. The bytes
# become a char array, not a string literal: no delimiter to escape, and no
# 64 KiB limit on literals (-Wpedantic's -Woverlength-strings).
file(READ "${INPUT}" hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," SODA_OPENAPI_BYTES "${hex}")
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
