# fuzz_model_loader: libFuzzer over soda::load_model and a short bout of what it
# accepts; fuzz_http_handler: libFuzzer over the server's request handling
# (Beast's parser, the router, http::api on a real SQLite store). Clang only;
# fuzz/run.sh configures a build, seeds corpora and runs both.
#
# libFuzzer only steers by coverage it can see, so the engine is compiled again
# here with the fuzzer's instrumentation (soda_common_fuzz, from soda_common's
# own source list) rather than instrumenting soda_common itself, which would
# force the sanitizers onto every other target of the same build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SODA_BUILD_FUZZ needs clang (CXX=clang++); "
                  "${CMAKE_CXX_COMPILER_ID} found, so fuzz_model_loader is not built")
  return()
endif()

set(soda_fuzz_sanitizers address,undefined)
set(soda_fuzz_compile_flags
  -fsanitize=${soda_fuzz_sanitizers}
  -fno-sanitize-recover=undefined  # UB must crash, or libFuzzer never saves the input
  -fno-omit-frame-pointer)

get_target_property(soda_common_dir soda_common SOURCE_DIR)
get_target_property(soda_common_sources soda_common SOURCES)
set(soda_common_fuzz_sources "")
foreach(src IN LISTS soda_common_sources)
  cmake_path(ABSOLUTE_PATH src BASE_DIRECTORY "${soda_common_dir}")
  list(APPEND soda_common_fuzz_sources "${src}")
endforeach()

add_library(soda_common_fuzz STATIC ${soda_common_fuzz_sources})
# Same include folders, definitions, options and dependencies as soda_common,
# whatever common/CMakeLists.txt grows to.
foreach(prop INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS LINK_LIBRARIES
             INTERFACE_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS INTERFACE_LINK_LIBRARIES)
  get_target_property(value soda_common ${prop})
  if(value)
    set_property(TARGET soda_common_fuzz PROPERTY ${prop} "${value}")
  endif()
endforeach()
target_compile_options(soda_common_fuzz PRIVATE -fsanitize=fuzzer-no-link ${soda_fuzz_compile_flags})
set_target_properties(soda_common_fuzz PROPERTIES UNITY_BUILD OFF)  # as soda_common (common/CMakeLists.txt)

add_executable(fuzz_model_loader model_loader_fuzzer.cpp)
target_compile_options(fuzz_model_loader PRIVATE -fsanitize=fuzzer ${soda_fuzz_compile_flags})
target_link_options(fuzz_model_loader PRIVATE -fsanitize=fuzzer,${soda_fuzz_sanitizers})
target_link_libraries(fuzz_model_loader PRIVATE soda_common_fuzz soda_warnings)

# The server, compiled again the same way (sodasumo_server_fuzz, from
# sodasumo_server_lib's own source list and properties, on soda_common_fuzz),
# so libFuzzer sees the coverage of the code under test. Only this library and
# the engine are compiled in this build: no tests, CLI or server binary.
if(NOT TARGET sodasumo_server_lib)
  return()
endif()
get_target_property(soda_server_dir sodasumo_server_lib SOURCE_DIR)
get_target_property(soda_server_sources sodasumo_server_lib SOURCES)
set(soda_server_fuzz_sources "")
foreach(src IN LISTS soda_server_sources)
  cmake_path(ABSOLUTE_PATH src BASE_DIRECTORY "${soda_server_dir}")
  list(APPEND soda_server_fuzz_sources "${src}")
endforeach()
# The sources server/ generates (the embedded OpenAPI document, the migration
# lists) are generated only as its own targets' sources: compiled on their own
# here, never #included by a unity file before they exist.
foreach(src IN LISTS soda_server_fuzz_sources)
  cmake_path(IS_PREFIX CMAKE_BINARY_DIR "${src}" generated)
  if(generated)
    set_source_files_properties("${src}" PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
endforeach()
add_library(sodasumo_server_fuzz STATIC ${soda_server_fuzz_sources})
foreach(prop INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS PRECOMPILE_HEADERS
             INTERFACE_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS)
  get_target_property(value sodasumo_server_lib ${prop})
  if(value)
    set_property(TARGET sodasumo_server_fuzz PROPERTY ${prop} "${value}")
  endif()
endforeach()
foreach(prop LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
  get_target_property(value sodasumo_server_lib ${prop})
  if(value)
    list(TRANSFORM value REPLACE "^soda_common$" "soda_common_fuzz")
    set_property(TARGET sodasumo_server_fuzz PROPERTY ${prop} "${value}")
  endif()
endforeach()
target_compile_options(sodasumo_server_fuzz PRIVATE -fsanitize=fuzzer-no-link ${soda_fuzz_compile_flags})
# server/CMakeLists.txt gives libpq's headers to its two libpq files as source
# properties, and those belong to that directory alone, so this copy needs them too.
find_package(PostgreSQL REQUIRED)
target_include_directories(sodasumo_server_fuzz PRIVATE ${PostgreSQL_INCLUDE_DIRS})

add_executable(fuzz_http_handler http_handler_fuzzer.cpp)
target_compile_options(fuzz_http_handler PRIVATE -fsanitize=fuzzer ${soda_fuzz_compile_flags})
target_compile_definitions(fuzz_http_handler PRIVATE
  SODA_FUZZ_SEED_MODEL="${CMAKE_SOURCE_DIR}/models/bulldozer.xml")
target_link_options(fuzz_http_handler PRIVATE -fsanitize=fuzzer,${soda_fuzz_sanitizers})
target_link_libraries(fuzz_http_handler PRIVATE sodasumo_server_fuzz soda_warnings)
