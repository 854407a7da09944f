# A program outside blockflow's tree, built against its installed package
# (tests/install/install_test.sh): it writes a block and builds a diagram in
# C++ with blockflow::engine, and loads a shipped diagram; and registers a
# diagram test with the package's blockflow_add_diagram_test, run by the
# installed program.
cmake_minimum_required(VERSION 3.20)
project(blockflow_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(blockflow 0.1 REQUIRED)

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE blockflow::engine)
target_compile_definitions(consumer PRIVATE BLOCKFLOW_DIAGRAMS="${blockflow_DIAGRAMS_DIR}")

enable_testing()
blockflow_add_diagram_test(consumer.lag ${CMAKE_CURRENT_SOURCE_DIR}/lag.test.yaml)
