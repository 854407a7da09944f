# A block plugin built outside blockflow, against its installed package:
#
#   cmake --install build --prefix $HOME/blockflow          # in blockflow's tree
#   cmake -S examples/plugin -B examples/plugin/build -DCMAKE_PREFIX_PATH=$HOME/blockflow
#   cmake --build examples/plugin/build
#   $HOME/blockflow/bin/blockflow run examples/plugin/fig3_super_twisting.yaml --allow-plugins
#
# The diagram names build/libblockflow_super_twisting.so under plugins:.
cmake_minimum_required(VERSION 3.20)
project(blockflow_super_twisting LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_package(blockflow 0.1 REQUIRED)

# A MODULE: a library made to be dlopen-ed. It links the engine's shared
# library, which the program that loads it has loaded already.
add_library(blockflow_super_twisting MODULE super_twisting.cc plugin.cc)
target_link_libraries(blockflow_super_twisting PRIVATE blockflow::engine)
target_compile_options(blockflow_super_twisting PRIVATE -Wall -Wextra -Wno-unused-parameter)
