# The Python module `evoprog` (pybind11; docs/library.md, "Python"). Built for
# Debian's own interpreter (/usr/bin/python3, which has python3-numpy and
# python3-pytest) unless Python_EXECUTABLE says otherwise. The module lands in
# build/python/: PYTHONPATH=build/python /usr/bin/python3 -c "import evoprog".
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "evoprog: pybind11 or the Python headers not found: no Python module (python3-pybind11, python3-dev)")
  return()
endif()
message(STATUS "evoprog: Python module for ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")

# The static library goes into a shared module: position-independent code.
set_target_properties(evoprog PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The pagmo2 peers compile as their own object library (src/CMakeLists.txt): the same.
if(TARGET evoprog_pagmo)
  set_target_properties(evoprog_pagmo PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
pybind11_add_module(evoprog_python MODULE src/module.cpp)
set_target_properties(evoprog_python PROPERTIES OUTPUT_NAME evoprog LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(evoprog_python PRIVATE evoprog evoprog_warnings nlohmann_json::nlohmann_json)

if(EVOPROG_TESTS)
  # pytest over python/tests; skipped (exit 77) when pytest is missing.
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run.py ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES LABELS python SKIP_RETURN_CODE 77 TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;EVOPROG_DATA_DIR=${PROJECT_SOURCE_DIR}/data;EVOPROG_CLI=$<TARGET_FILE:evoprog_cli>")
endif()

# `cmake --install` puts the module where Debian's interpreter looks under the
# prefix: PREFIX/lib/python3.X/dist-packages (on sys.path of /usr/bin/python3
# for the prefixes /usr and /usr/local). Another interpreter (a venv, another
# distribution): -DEVOPROG_PYTHON_INSTALL_DIR=its site-packages, relative to
# the prefix or absolute.
set(EVOPROG_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the Python module evoprog (relative to the prefix, or absolute)")
# Linked with its final run path (Open MPI's folder comes as a link option):
# nothing for the install to rewrite.
set_target_properties(evoprog_python PROPERTIES BUILD_WITH_INSTALL_RPATH ON)
install(TARGETS evoprog_python LIBRARY DESTINATION ${EVOPROG_PYTHON_INSTALL_DIR})
