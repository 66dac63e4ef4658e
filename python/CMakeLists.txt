# The Python module `sodasumo` (src/module.cpp) over the engine compiled as
# position-independent code. Built into build/<preset>/python, so
# PYTHONPATH=build/dev/python /usr/bin/python3 -c 'import sodasumo' works from a
# build; `cmake --install` copies it into the interpreter's dist-packages under
# the install prefix (/usr/local/lib/python3.11/dist-packages by default),
# which Debian's /usr/bin/python3 searches.
pybind11_add_module(sodasumo_python MODULE src/module.cpp)
set_target_properties(sodasumo_python PROPERTIES
  OUTPUT_NAME sodasumo
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(sodasumo_python PRIVATE soda_common soda_warnings)

set(SODA_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE STRING
    "Where cmake --install puts the module, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS sodasumo_python LIBRARY DESTINATION ${SODA_PYTHON_INSTALL_DIR} COMPONENT python)

if(SODA_BUILD_TESTS)
  # pytest under CTest, with Debian's interpreter and the module just built;
  # the tests compare with the real sodasumo binary.
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SODASUMO_CLI=$<TARGET_FILE:sodasumo>;SODA_SHARED_MODELS_DEFAULT=${SODA_SHARED_MODELS};SODA_PROJECT_MODELS=${CMAKE_SOURCE_DIR}/models")
endif()
