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
# The shell commands of docs/python.md (its Python is run by
# tests/python/test_docs.py), with `python3` the interpreter the module is
# built for.
if(BLOCKFLOW_PYTHON_EXECUTABLE)
  get_filename_component(python_dir ${BLOCKFLOW_PYTHON_EXECUTABLE} DIRECTORY)
  add_test(NAME docs.python
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_markdown.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   ${CMAKE_SOURCE_DIR}/docs/python.md)
  set_tests_properties(docs.python PROPERTIES TIMEOUT 600
    ENVIRONMENT "PATH=${python_dir}:$ENV{PATH};MPLBACKEND=Agg")
endif()

# The commands of docs/outputs.md: logs in MAT and HDF5, in a build that
# writes both.
if(BLOCKFLOW_HAVE_MATIO AND BLOCKFLOW_HAVE_HDF5)
  add_test(NAME docs.outputs
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_markdown.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   ${CMAKE_SOURCE_DIR}/docs/outputs.md)
  set_tests_properties(docs.outputs PROPERTIES TIMEOUT 300)
endif()

# The commands of docs/cluster.md: a sweep as shards, merged, against one
# invocation.
add_test(NAME docs.cluster
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_markdown.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 ${CMAKE_SOURCE_DIR}/docs/cluster.md)
set_tests_properties(docs.cluster PROPERTIES TIMEOUT 300)
