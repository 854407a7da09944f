# The pages' commands, run as a reader runs them (run_markdown.sh): every
# command of docs/tutorial.md, with the files it saves, and the
# build/bin/blockflow commands of README.md. They need the program, and
# gnuplot for their plots.
find_program(GNUPLOT gnuplot)
if(GNUPLOT)
  add_test(NAME docs.tutorial
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_markdown.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   ${CMAKE_SOURCE_DIR}/docs/tutorial.md)
  add_test(NAME docs.readme
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_markdown.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   ${CMAKE_SOURCE_DIR}/README.md build/bin/blockflow)
  set_tests_properties(docs.tutorial docs.readme PROPERTIES TIMEOUT 600)
endif()
