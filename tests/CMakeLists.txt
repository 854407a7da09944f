include(GoogleTest)

# One test program per folder; each TEST is its own ctest entry.
# Compiled diagrams go to a cache of the build's own (docs/compiled.md),
# never the user's.
set(BLOCKFLOW_TEST_CACHE_DIR ${CMAKE_BINARY_DIR}/test-cache)
function(blockflow_test_program name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE blockflow_engine GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    BLOCKFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    BLOCKFLOW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                       PROPERTIES TIMEOUT 300 DISCOVERY_TIMEOUT 60
                                  ENVIRONMENT BLOCKFLOW_CACHE_DIR=${BLOCKFLOW_TEST_CACHE_DIR})
endfunction()

blockflow_test_program(engine_tests engine)
blockflow_test_program(blocks_tests blocks)
blockflow_test_program(solver_tests solvers)
# fast_serial_vector_test calls SUNDIALS itself: the library's serial
# vector to compare with, and ERKStep.
if(TARGET solver_tests)
  target_link_libraries(solver_tests PRIVATE SUNDIALS::arkode SUNDIALS::nvecserial)
endif()
blockflow_test_program(diagram_tests diagrams)
# Compiled diagrams against the interpreter.
blockflow_test_program(compiled_tests compiled)
# The log writers of engine/logs, read back through matio and HDF5's own
# calls: built when both libraries are (docs/outputs.md).
if(BLOCKFLOW_HAVE_MATIO AND BLOCKFLOW_HAVE_HDF5)
  blockflow_test_program(logs_tests logs)
  target_include_directories(logs_tests PRIVATE ${MATIO_INCLUDE_DIRS} ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(logs_tests PRIVATE ${MATIO_LIBRARY} ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
  target_compile_definitions(logs_tests PRIVATE BLOCKFLOW_CLI="$<TARGET_FILE:blockflow>")
  add_dependencies(logs_tests blockflow)
endif()
# The hand-written Figure 3 loop against the engine (bench/hand_written_fig3.h).
blockflow_test_program(bench_tests bench)
if(TARGET bench_tests)
  target_link_libraries(bench_tests PRIVATE blockflow_hand_written)
  # The table of `make bench` (it needs no Google Benchmark).
  target_sources(bench_tests PRIVATE ${CMAKE_SOURCE_DIR}/bench/bench_table.cc)
endif()

# Counting allocations replaces the global operator new, so this test has a
# program of its own.
add_executable(allocation_test allocation/allocation_test.cc)
target_link_libraries(allocation_test PRIVATE blockflow_engine GTest::gtest)
target_compile_definitions(allocation_test PRIVATE BLOCKFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(BLOCKFLOW_HAVE_HDF5)
  target_compile_definitions(allocation_test PRIVATE BLOCKFLOW_HAVE_HDF5)  # its Hdf5Sink test
endif()
add_test(NAME allocation_test COMMAND allocation_test)
add_test(NAME allocation_test.compiled COMMAND allocation_test --compiled)
set_tests_properties(allocation_test.compiled PROPERTIES ENVIRONMENT BLOCKFLOW_CACHE_DIR=${BLOCKFLOW_TEST_CACHE_DIR})
add_subdirectory(cli)
# The commands of docs/tutorial.md and README.md.
add_subdirectory(docs)
add_subdirectory(plugins)
# The Python module, when it is built.
add_subdirectory(python)
# Installing, and building against the installed package.
if(NOT BLOCKFLOW_FUZZ)
  add_subdirectory(install)
endif()
# The loader's tests of plugins load the test plugins.
add_dependencies(engine_tests blockflow_test_blocks blockflow_duplicate_type blockflow_no_entry_point
                 blockflow_wrong_abi blockflow_registration_throws)
target_compile_definitions(engine_tests PRIVATE
  BLOCKFLOW_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:blockflow_test_blocks>")

# Malformed diagrams and failing runs, each with the error it must give.
foreach(dir bad_diagrams failing_runs fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The shipped diagrams' tests, one ctest each, and the runner's own lag test.
file(GLOB shipped_diagram_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/diagrams/tests/*.test.yaml)
foreach(file ${shipped_diagram_tests} ${CMAKE_CURRENT_SOURCE_DIR}/diagram_tests/lag.test.yaml)
  get_filename_component(stem ${file} NAME_WE)
  blockflow_add_diagram_test(diagram.${stem} ${file})
endforeach()

# The rooms of docs/layout.md: no include runs against them.
add_test(NAME layout.rooms COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_rooms.sh ${CMAKE_SOURCE_DIR})
add_test(NAME layout.function_length COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_function_length.sh ${CMAKE_SOURCE_DIR})
add_test(NAME layout.citations COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_citations.sh ${CMAKE_SOURCE_DIR})

# ---- Log formats read from Python (issue 17, docs/outputs.md) ----------------
# tests/python/test_log_formats.py reads the .mat and .h5 logs of `blockflow
# run` with scipy.io and h5py, under Debian's /usr/bin/python3 (where
# python3-pytest, python3-scipy and python3-h5py install); without pytest
# the test is registered as skipped, saying why.
set(BLOCKFLOW_LOG_FORMATS_PYTHON /usr/bin/python3 CACHE FILEPATH
    "the Python that runs tests/python/test_log_formats.py (with pytest, scipy, h5py)")
execute_process(COMMAND ${BLOCKFLOW_LOG_FORMATS_PYTHON} -c "import pytest"
                RESULT_VARIABLE log_formats_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(log_formats_no_pytest EQUAL 0 AND BLOCKFLOW_HAVE_MATIO AND BLOCKFLOW_HAVE_HDF5)
  add_test(NAME python.log_formats
           COMMAND ${BLOCKFLOW_LOG_FORMATS_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_log_formats.py)
  set_tests_properties(python.log_formats PROPERTIES
    ENVIRONMENT "BLOCKFLOW_CLI=$<TARGET_FILE:blockflow>;BLOCKFLOW_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    TIMEOUT 300)
else()
  set(log_formats_why "pytest is not installed for ${BLOCKFLOW_LOG_FORMATS_PYTHON} (Debian: python3-pytest)")
  if(NOT (BLOCKFLOW_HAVE_MATIO AND BLOCKFLOW_HAVE_HDF5))
    set(log_formats_why "this build has no MAT or no HDF5 support")
  endif()
  message(STATUS "python.log_formats: skipped, ${log_formats_why}")
  add_test(NAME python.log_formats COMMAND ${CMAKE_COMMAND} -E echo "skipped: ${log_formats_why}")
  set_tests_properties(python.log_formats PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endif()
# ---- end of the log formats' Python test -------------------------------------
