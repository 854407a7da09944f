include(GoogleTest)

# One test program per folder; each TEST is its own ctest entry.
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
                       PROPERTIES TIMEOUT 300 DISCOVERY_TIMEOUT 60)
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
add_test(NAME allocation_test COMMAND allocation_test)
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
