# blockflow_add_diagram_test(NAME FILE [ARGS...])
#
# Registers a diagram test file (*.test.yaml) in ctest: the test runs
# `blockflow test FILE ARGS...` (ARGS such as --allow-plugins), which fails
# when an expectation does not hold and reports bad input with exit code 2.
# The program is the target blockflow::blockflow: this project's own in its
# build tree, the installed one for a project that found the package with
# find_package(blockflow).
function(blockflow_add_diagram_test NAME FILE)
  add_test(NAME ${NAME} COMMAND $<TARGET_FILE:blockflow::blockflow> test ${FILE} ${ARGN})
  set_tests_properties(${NAME} PROPERTIES LABELS diagram)
endfunction()
