# Benchmarks (Google Benchmark, Debian's libbenchmark-dev): `make bench`,
# which prints one table of its own (bench_table.h, main.cc).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
add_executable(blockflow_bench ${bench_sources} main.cc bench_table.cc)
target_link_libraries(blockflow_bench PRIVATE blockflow_engine blockflow_hand_written benchmark::benchmark)
target_compile_definitions(blockflow_bench PRIVATE BLOCKFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           BLOCKFLOW_CLI="$<TARGET_FILE:blockflow>"
                           BLOCKFLOW_LIBRARY_DIR="$<TARGET_FILE_DIR:blockflow_engine>")
add_dependencies(blockflow_bench blockflow)
