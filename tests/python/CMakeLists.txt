# The Python module's tests (docs/python.md), one ctest entry per file, run
# by pytest with the interpreter the module was built for. They need
# python3-pytest; without it (or without the module) they are not added,
# and configuring says so.
if(NOT BLOCKFLOW_PYTHON_EXECUTABLE)
  return()
endif()
execute_process(COMMAND ${BLOCKFLOW_PYTHON_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(STATUS "blockflow: the Python tests need pytest (Debian: python3-pytest); not added")
  return()
endif()
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
# test_log_formats.py needs the program, not the module: tests/CMakeLists.txt
# registers it (python.log_formats) whether or not the module is built.
list(FILTER tests EXCLUDE REGEX "/test_log_formats\\.py$")
foreach(test ${tests})
  get_filename_component(name ${test} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME python.${name}
           COMMAND ${BLOCKFLOW_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${BLOCKFLOW_PYTHON_PATH}:${CMAKE_CURRENT_SOURCE_DIR};BLOCKFLOW_EXE=$<TARGET_FILE:blockflow>;BLOCKFLOW_SOURCE_DIR=${CMAKE_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endforeach()
