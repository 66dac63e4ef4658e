cmake_minimum_required(VERSION 3.25)
project(sodasumo VERSION 0.1.0 LANGUAGES CXX)

# Bouts must be bit-identical on every build type and machine: no contraction of
# a*b+c into FMA, no fast-math, one language standard everywhere.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(SODA_WERROR "Treat warnings as errors" OFF)
option(SODA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SODA_BUILD_TESTS "Build the tests" ON)
option(SODA_BUILD_BENCH "Build the benchmarks" ON)
option(SODA_BUILD_SERVER "Build the tournament server" ON)
option(SODA_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SODA_TEST_POSTGRES_PASS "Register the server tests a second time, on PostgreSQL (pg.*)" ON)
set(SODA_SHARED_MODELS "${CMAKE_SOURCE_DIR}/../shared/models" CACHE PATH
    "Folder of real SodaConstructor models; tests that need it skip when absent")
set(SODA_SHARED_REFERENCE "${CMAKE_SOURCE_DIR}/../shared/reference" CACHE PATH
    "Folder of reference trajectories from the original engines")

include(cmake/warnings.cmake)

find_package(pugixml REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tl-expected REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# Static archives of the two small C/C++ libraries the engine uses: a
# `sodasumo bout` is a short process, and every shared object costs start-up.
find_library(XXHASH_STATIC NAMES libxxhash.a REQUIRED)
# The server and the CLI's client commands: Debian's Boost 1.81 (not the
# default 1.74), linked statically so `sodasumo bout` does not pay for it at start-up.
set(Boost_USE_STATIC_LIBS ON)
find_package(Boost 1.81...<1.82 CONFIG REQUIRED COMPONENTS url)
find_package(SQLiteCpp REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
# The Python module `sodasumo` (python/): on when Debian's pybind11 is installed.
# Debian's own interpreter (where python3-numpy and python3-pytest live), not
# whichever python3 comes first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built and tested for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# Off under the sanitizers: an ASan module cannot load into Debian's python3.
if(pybind11_FOUND AND NOT SODA_SANITIZE)
  set(soda_python_default ON)
else()
  set(soda_python_default OFF)
endif()
option(SODA_BUILD_PYTHON "Build the Python module sodasumo (needs python3-pybind11)" ${soda_python_default})
option(SODA_STATIC_RUNTIME "Link libstdc++ and libgcc statically into executables (faster start-up)" ON)

add_subdirectory(common)
add_subdirectory(cli)
if(SODA_BUILD_SERVER)
  add_subdirectory(server)
endif()

if(SODA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
# After enable_testing(), so its pytest suite is registered with CTest.
if(SODA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(SODA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(SODA_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
