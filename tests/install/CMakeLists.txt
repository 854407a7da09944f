# The installed package, used from outside: `cmake --install` into
# build/install-test/prefix, then a C++ consumer and the example plugin,
# each configured and built against it with find_package(blockflow).
set(WORK ${CMAKE_BINARY_DIR}/install-test)
file(MAKE_DIRECTORY ${WORK})
set(FLAGS "")
if(BLOCKFLOW_SANITIZE)
  list(JOIN BLOCKFLOW_SANITIZERS " " FLAGS)
endif()
foreach(step install consumer plugin)
  add_test(NAME install.${step}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${step} ${CMAKE_BINARY_DIR} ${WORK}
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER} "${FLAGS}")
  set_tests_properties(install.${step} PROPERTIES LABELS install TIMEOUT 300)
endforeach()
set_tests_properties(install.install PROPERTIES FIXTURES_SETUP blockflow_installed)
set_tests_properties(install.consumer install.plugin PROPERTIES FIXTURES_REQUIRED blockflow_installed)
# The Python module, when it is built: imported from the prefix.
if(BLOCKFLOW_PYTHON_EXECUTABLE)
  add_test(NAME install.python
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh python ${CMAKE_BINARY_DIR} ${WORK}
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER} "${FLAGS}")
  set_tests_properties(install.python PROPERTIES LABELS install TIMEOUT 300
    FIXTURES_REQUIRED blockflow_installed
    ENVIRONMENT "BLOCKFLOW_PYTHON=${BLOCKFLOW_PYTHON_EXECUTABLE};BLOCKFLOW_PYTHON_DIR=${BLOCKFLOW_PYTHON_INSTALL_DIR}")
endif()
