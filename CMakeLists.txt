cmake_minimum_required(VERSION 3.20)
project(blockflow VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
include(GNUInstallDirs)
# The installed program finds the installed engine library next to it.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Every dependency is a Debian package; nothing is vendored or downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED
             COMPONENTS cvode arkode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
find_package(yaml-cpp REQUIRED)
find_package(muparser REQUIRED)
find_package(CLI11 REQUIRED)
# Log formats besides CSV (docs/outputs.md), each optional: MAT files through
# libmatio, HDF5 through libhdf5's C API. -DBLOCKFLOW_MATIO=OFF or
# -DBLOCKFLOW_HDF5=OFF builds without one even when it is installed.
option(BLOCKFLOW_MATIO "Write MAT logs when libmatio is found" ON)
option(BLOCKFLOW_HDF5 "Write HDF5 logs when libhdf5 is found" ON)
if(BLOCKFLOW_MATIO)
  find_path(MATIO_INCLUDE_DIR matio.h)
  find_library(MATIO_LIBRARY matio)
endif()
# Reports an optional part of the build and sets BLOCKFLOW_HAVE_<X> for
# the option BLOCKFLOW_<X>: on when the option is on and `found` is true.
function(blockflow_optional option found what on_detail missing_hint)
  string(REPLACE "BLOCKFLOW_" "BLOCKFLOW_HAVE_" have ${option})
  if(${option} AND found)
    set(${have} ON PARENT_SCOPE)
    message(STATUS "${what}: on, ${on_detail}")
  else()
    set(${have} OFF PARENT_SCOPE)
    if(${option})
      message(STATUS "${what}: off, ${missing_hint}")
    else()
      message(STATUS "${what}: off (${option}=OFF)")
    endif()
  endif()
endfunction()
set(MATIO_FOUND OFF)
if(MATIO_INCLUDE_DIR AND MATIO_LIBRARY)
  set(MATIO_FOUND ON)
endif()
blockflow_optional(BLOCKFLOW_MATIO "${MATIO_FOUND}" "MAT logs (--out x.mat)" "through ${MATIO_LIBRARY}"
                   "libmatio not found (Debian: apt-get install libmatio-dev)")
# matio.h is usually in /usr/include, which must not be named again.
if(BLOCKFLOW_HAVE_MATIO AND NOT MATIO_INCLUDE_DIR IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
  set(MATIO_INCLUDE_DIRS ${MATIO_INCLUDE_DIR})
else()
  set(MATIO_INCLUDE_DIRS "")
endif()
if(BLOCKFLOW_HDF5)
  enable_language(C)  # FindHDF5 compiles a C test
  find_package(HDF5 COMPONENTS C QUIET)
endif()
blockflow_optional(BLOCKFLOW_HDF5 "${HDF5_FOUND}" "HDF5 logs (--out x.h5)" "HDF5 ${HDF5_VERSION}"
                   "libhdf5 not found (Debian: apt-get install libhdf5-dev)")

# Studies across machines (docs/cluster.md#mpi): the MPI module,
# libblockflow_mpi.so, which the engine loads only in a process that mpirun
# started, so that nothing else links MPI. -DBLOCKFLOW_MPI=OFF builds
# without it even when MPI is installed.
option(BLOCKFLOW_MPI "Build the MPI module when MPI is found" ON)
if(BLOCKFLOW_MPI)
  enable_language(C)
  find_package(MPI COMPONENTS C QUIET)
endif()
blockflow_optional(BLOCKFLOW_MPI "${MPI_C_FOUND}" "MPI studies (mpirun -np N blockflow sweep)" "MPI ${MPI_C_VERSION}"
                   "MPI not found (Debian: apt-get install libopenmpi-dev openmpi-bin)")

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Checked builds, each in a build directory of its own (see the Makefile):
#   BLOCKFLOW_SANITIZE  everything with AddressSanitizer and UBSan, where
#                       undefined behaviour aborts (`make test-sanitize`);
#   BLOCKFLOW_FUZZ      the libFuzzer targets of tests/fuzz, clang only, with
#                       the same sanitizers (`make fuzz`).
option(BLOCKFLOW_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(BLOCKFLOW_FUZZ "Build the libFuzzer targets (clang)" OFF)
set(BLOCKFLOW_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
if(BLOCKFLOW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BLOCKFLOW_FUZZ needs clang: configure a build directory of its own "
                        "with -DCMAKE_CXX_COMPILER=clang++ (or run `make fuzz`)")
  endif()
  # Coverage for libFuzzer everywhere; the fuzzer target links its driver.
  add_compile_options(-fsanitize=fuzzer-no-link ${BLOCKFLOW_SANITIZERS})
  add_link_options(${BLOCKFLOW_SANITIZERS})
elseif(BLOCKFLOW_SANITIZE)
  add_compile_options(${BLOCKFLOW_SANITIZERS})
  add_link_options(${BLOCKFLOW_SANITIZERS})
endif()

# The engine library: engine, solvers and the built-in blocks, shared, so
# that the program, a C++ consumer and the block plugins it loads (dlopen)
# all use one copy of it: a plugin links against libblockflow_engine.so,
# and the dynamic loader satisfies that with the copy the program already
# has loaded (same soname). Calls inside the library stay direct
# (-fno-semantic-interposition), as in a static build.
# The rooms (docs/layout.md): engine/ the core, engine/load/ the YAML
# loader, engine/study/ studies and diagram tests, engine/tools/ pictures
# and plots; solvers/; blocks/ by family.
file(GLOB BLOCKFLOW_ENGINE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/engine/*.cc
     ${CMAKE_SOURCE_DIR}/engine/load/*.cc
     ${CMAKE_SOURCE_DIR}/engine/logs/*.cc
     ${CMAKE_SOURCE_DIR}/engine/study/*.cc
     ${CMAKE_SOURCE_DIR}/engine/tools/*.cc
     ${CMAKE_SOURCE_DIR}/solvers/*.cc
     ${CMAKE_SOURCE_DIR}/blocks/*.cc
     ${CMAKE_SOURCE_DIR}/blocks/*/*.cc)
# The program's main, which hands the command line the built-in blocks.
set(BLOCKFLOW_MAIN ${CMAKE_SOURCE_DIR}/blocks/blockflow_main.cc)
list(REMOVE_ITEM BLOCKFLOW_ENGINE_SOURCES ${BLOCKFLOW_MAIN})
# The MAT and HDF5 writers are built when their library is found.
if(NOT BLOCKFLOW_HAVE_MATIO)
  list(REMOVE_ITEM BLOCKFLOW_ENGINE_SOURCES ${CMAKE_SOURCE_DIR}/engine/logs/mat_sink.cc
       ${CMAKE_SOURCE_DIR}/engine/logs/mat_writer.cc ${CMAKE_SOURCE_DIR}/engine/logs/mat_table.cc)
endif()
if(NOT BLOCKFLOW_HAVE_HDF5)
  list(REMOVE_ITEM BLOCKFLOW_ENGINE_SOURCES ${CMAKE_SOURCE_DIR}/engine/logs/hdf5_sink.cc
       ${CMAKE_SOURCE_DIR}/engine/logs/hdf5_support.cc ${CMAKE_SOURCE_DIR}/engine/logs/hdf5_table.cc)
endif()
# The headers the code generator copies into generated files
# (docs/compiled.md): the compiled schedule's frame and the blocks' kernels,
# built into the engine as text by cmake/EmbedSources.cmake.
file(GLOB BLOCKFLOW_KERNEL_HEADERS CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}
     ${CMAKE_SOURCE_DIR}/blocks/kernels/*.h)
set(BLOCKFLOW_EMBEDDED_HEADERS engine/compiled_abi.h ${BLOCKFLOW_KERNEL_HEADERS})
list(TRANSFORM BLOCKFLOW_EMBEDDED_HEADERS PREPEND ${CMAKE_SOURCE_DIR}/ OUTPUT_VARIABLE BLOCKFLOW_EMBEDDED_PATHS)
list(JOIN BLOCKFLOW_EMBEDDED_HEADERS "," BLOCKFLOW_EMBEDDED_LIST)
set(BLOCKFLOW_EMBEDDED_CC ${CMAKE_BINARY_DIR}/generated/embedded_sources.cc)
add_custom_command(
  OUTPUT ${BLOCKFLOW_EMBEDDED_CC}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${BLOCKFLOW_EMBEDDED_CC} -DROOT=${CMAKE_SOURCE_DIR}
          -DFILES=${BLOCKFLOW_EMBEDDED_LIST} -P ${CMAKE_SOURCE_DIR}/cmake/EmbedSources.cmake
  DEPENDS ${BLOCKFLOW_EMBEDDED_PATHS} ${CMAKE_SOURCE_DIR}/cmake/EmbedSources.cmake
  COMMENT "Embedding the kernel headers for compiled diagrams" VERBATIM)
list(APPEND BLOCKFLOW_ENGINE_SOURCES ${BLOCKFLOW_EMBEDDED_CC})
add_library(blockflow_engine SHARED ${BLOCKFLOW_ENGINE_SOURCES})
add_library(blockflow::engine ALIAS blockflow_engine)
set_target_properties(blockflow_engine PROPERTIES
  EXPORT_NAME engine
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_options(blockflow_engine PRIVATE -fno-semantic-interposition)
# Compiled diagrams are compiled by the compiler that built the engine.
set_property(SOURCE ${CMAKE_SOURCE_DIR}/engine/compiled.cc APPEND PROPERTY COMPILE_DEFINITIONS
             BLOCKFLOW_CXX_COMPILER="${CMAKE_CXX_COMPILER}" BLOCKFLOW_VERSION="${PROJECT_VERSION}")
# Every header is included under the project's prefix,
# #include "blockflow/engine/block.h", in this tree as once installed, so
# that a consumer's own engine/ cannot shadow ours. In the build tree,
# include/blockflow is a link to the source tree.
set(BLOCKFLOW_BUILD_INCLUDE_DIR ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${BLOCKFLOW_BUILD_INCLUDE_DIR})
if(NOT EXISTS ${BLOCKFLOW_BUILD_INCLUDE_DIR}/blockflow)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR} ${BLOCKFLOW_BUILD_INCLUDE_DIR}/blockflow SYMBOLIC)
endif()
target_include_directories(blockflow_engine PUBLIC
  $<BUILD_INTERFACE:${BLOCKFLOW_BUILD_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(blockflow_engine
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint
          yaml-cpp muparser::muparser ${CMAKE_DL_LIBS})
# Only the files of engine/logs that need a library see it, and only the
# ones that choose a writer see which are built, so that the rest of the
# engine compiles the same either way.
set(BLOCKFLOW_LOGS ${CMAKE_SOURCE_DIR}/engine/logs)
if(BLOCKFLOW_HAVE_MATIO)
  set_property(SOURCE ${BLOCKFLOW_LOGS}/log_formats.cc APPEND PROPERTY COMPILE_DEFINITIONS BLOCKFLOW_HAVE_MATIO)
  set_property(SOURCE ${BLOCKFLOW_LOGS}/mat_sink.cc ${BLOCKFLOW_LOGS}/mat_writer.cc ${BLOCKFLOW_LOGS}/mat_table.cc
               APPEND PROPERTY INCLUDE_DIRECTORIES ${MATIO_INCLUDE_DIRS})
  target_link_libraries(blockflow_engine PRIVATE ${MATIO_LIBRARY})
endif()
if(BLOCKFLOW_HAVE_HDF5)
  set_property(SOURCE ${BLOCKFLOW_LOGS}/log_formats.cc ${BLOCKFLOW_LOGS}/mat_writer.cc
               APPEND PROPERTY COMPILE_DEFINITIONS BLOCKFLOW_HAVE_HDF5)
  set_property(SOURCE ${BLOCKFLOW_LOGS}/hdf5_sink.cc ${BLOCKFLOW_LOGS}/hdf5_support.cc ${BLOCKFLOW_LOGS}/hdf5_table.cc
                      ${BLOCKFLOW_LOGS}/mat_writer.cc
               APPEND PROPERTY INCLUDE_DIRECTORIES ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(blockflow_engine PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
endif()

if(BLOCKFLOW_HAVE_MPI)
  add_library(blockflow_mpi MODULE ${CMAKE_SOURCE_DIR}/engine/mpi/mpi_transport.cc)
  target_link_libraries(blockflow_mpi PRIVATE blockflow_engine MPI::MPI_C)
  # The C API only (not the C++ bindings that mpi.h would pull in).
  target_compile_definitions(blockflow_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  set_target_properties(blockflow_mpi PROPERTIES PREFIX "lib")
  install(TARGETS blockflow_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()

# The command-line program: build/bin/blockflow.
file(GLOB BLOCKFLOW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/engine/cli/*.cc)
add_executable(blockflow ${BLOCKFLOW_CLI_SOURCES} ${BLOCKFLOW_MAIN})
add_executable(blockflow::blockflow ALIAS blockflow)
target_link_libraries(blockflow PRIVATE blockflow_engine CLI11::CLI11)

# Installing: `cmake --install build --prefix P` installs the program, the
# engine library and its headers (P/include/blockflow, included as
# #include <blockflow/engine/block.h> with blockflow::engine), the shipped
# diagrams (P/share/blockflow/diagrams) and a CMake package, so that
# another project builds diagrams, blocks and plugins with
# find_package(blockflow) and blockflow::engine, and registers its diagram
# tests with blockflow_add_diagram_test.
set_target_properties(blockflow PROPERTIES EXPORT_NAME blockflow)
install(TARGETS blockflow blockflow_engine EXPORT blockflowTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The loader's internal headers include yaml-cpp, a private dependency.
install(DIRECTORY engine blocks solvers DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/blockflow
        FILES_MATCHING PATTERN "*.h"
        PATTERN "cli" EXCLUDE
        PATTERN "raw.h" EXCLUDE
        PATTERN "values.h" EXCLUDE
        PATTERN "study_file.h" EXCLUDE
        PATTERN "mat_writer.h" EXCLUDE
        PATTERN "hdf5_support.h" EXCLUDE)
set(BLOCKFLOW_DIAGRAMS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/blockflow/diagrams)
# The diagrams' own tests cite files of the source tree (golden CSVs).
install(DIRECTORY diagrams/ DESTINATION ${BLOCKFLOW_DIAGRAMS_INSTALL_DIR}
        PATTERN "tests" EXCLUDE)
include(CMakePackageConfigHelpers)
set(BLOCKFLOW_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/blockflow)
install(EXPORT blockflowTargets NAMESPACE blockflow:: DESTINATION ${BLOCKFLOW_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/blockflowConfig.cmake.in
  ${CMAKE_BINARY_DIR}/blockflowConfig.cmake
  INSTALL_DESTINATION ${BLOCKFLOW_CMAKE_INSTALL_DIR}
  PATH_VARS BLOCKFLOW_DIAGRAMS_INSTALL_DIR)
# Before 1.0 a minor version may change the library's ABI.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/blockflowConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/blockflowConfig.cmake ${CMAKE_BINARY_DIR}/blockflowConfigVersion.cmake
              cmake/blockflowDiagramTest.cmake
        DESTINATION ${BLOCKFLOW_CMAKE_INSTALL_DIR})

# The Figure 3 loop written by hand, without the engine (bench/hand_written_fig3.h):
# the reference of the benchmarks and of tests/bench. It needs no Google
# Benchmark; from blockflow it uses only the portable random stream
# (engine/random.h).
add_library(blockflow_hand_written bench/hand_written_fig3.cc)
target_link_libraries(blockflow_hand_written
  PUBLIC blockflow_engine
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense)

# blockflow_add_diagram_test(NAME FILE [ARGS...]), as the installed package
# gives it to other projects.
include(cmake/blockflowDiagramTest.cmake)

# The Python module (python/, docs/python.md), when Python's headers, NumPy
# and pybind11 are installed; not in the checked builds (a sanitized
# extension needs its runtime preloaded into the interpreter).
option(BLOCKFLOW_PYTHON "Build the Python module" ON)
if(BLOCKFLOW_PYTHON AND NOT BLOCKFLOW_SANITIZE AND NOT BLOCKFLOW_FUZZ)
  add_subdirectory(python)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# Benchmarks, when Google Benchmark is installed: `make bench`.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()

# Example programs.
add_executable(example_build_in_cpp examples/build_in_cpp.cc)
target_link_libraries(example_build_in_cpp PRIVATE blockflow_engine)

# The paper's reproduction (`make paper`): cases 1-3 and the experiment
# analogues of diagrams/paper/, and docs/RESULTS.md written from their runs.
add_executable(paper_reproduce examples/paper/reproduce.cc examples/paper/analysis.cc)
target_link_libraries(paper_reproduce PRIVATE blockflow_engine CLI11::CLI11 yaml-cpp)
