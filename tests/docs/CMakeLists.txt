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

# The commands of docs/outputs.md: logs in MAT and HDF5, in a build that
# writes both.
if(BLOCKFLOW_HAVE_MATIO AND BLOCKFLOW_HAVE_HDF5)
  add_test(NAME docs.outputs
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_markdown.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   ${CMAKE_SOURCE_DIR}/docs/outputs.md)
  set_tests_properties(docs.outputs PROPERTIES TIMEOUT 300)
endif()
