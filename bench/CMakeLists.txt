# Benchmarks (Google Benchmark, Debian's libbenchmark-dev): `make bench`.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
add_executable(blockflow_bench ${bench_sources})
target_link_libraries(blockflow_bench PRIVATE blockflow_engine blockflow_hand_written
                      benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(blockflow_bench PRIVATE BLOCKFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
