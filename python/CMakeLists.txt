# The Python module `blockflow` (docs/python.md): pybind11 bindings of the
# engine (python/src, the extension blockflow._blockflow) and the package
# around them (python/blockflow). Built when Python's headers, NumPy and
# pybind11 are found (Debian: python3-dev, python3-numpy, pybind11-dev).
#
# Debian's packages install NumPy and pytest for Debian's interpreter, so
# that is the one used when it exists and none was named
# (-DPython_EXECUTABLE=...): a python3 found first on PATH (pyenv, a venv)
# may have neither.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python_FOUND OR NOT Python_NumPy_FOUND OR NOT Python_Development.Module_FOUND)
  message(STATUS "blockflow: no Python module: it needs Python's headers and NumPy "
                 "(Debian: python3-dev python3-numpy); `make deps` installs them")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "blockflow: no Python module: pybind11 was not found (Debian: pybind11-dev)")
  return()
endif()
message(STATUS "blockflow: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")

# The package in the build tree: build/python/blockflow, importable with
# PYTHONPATH=build/python.
set(BLOCKFLOW_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/blockflow)
file(GLOB BLOCKFLOW_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/blockflow/*.py)
foreach(file ${BLOCKFLOW_PYTHON_SOURCES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${BLOCKFLOW_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

file(GLOB BLOCKFLOW_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(blockflow_python ${BLOCKFLOW_BINDING_SOURCES})
target_link_libraries(blockflow_python PRIVATE blockflow_engine yaml-cpp)
target_compile_definitions(blockflow_python PRIVATE BLOCKFLOW_VERSION="${PROJECT_VERSION}")
set_target_properties(blockflow_python PROPERTIES
  OUTPUT_NAME _blockflow
  LIBRARY_OUTPUT_DIRECTORY ${BLOCKFLOW_PYTHON_PACKAGE_DIR})
# pybind11 hides the module's symbols; the engine's warnings apply too.
target_compile_options(blockflow_python PRIVATE -Wall -Wextra -Wno-unused-parameter)

# Installing: into the interpreter's site-packages under the prefix
# (P/lib/python3.X/site-packages/blockflow), with a run path to the
# engine library in P/lib.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '', 'base': ''}).lstrip('/'))"
  OUTPUT_VARIABLE BLOCKFLOW_PYTHON_DEFAULT_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
set(BLOCKFLOW_PYTHON_INSTALL_DIR ${BLOCKFLOW_PYTHON_DEFAULT_INSTALL_DIR} CACHE STRING
    "where the Python package is installed, relative to the prefix")
file(RELATIVE_PATH to_libdir /${BLOCKFLOW_PYTHON_INSTALL_DIR}/blockflow /${CMAKE_INSTALL_LIBDIR})
set_target_properties(blockflow_python PROPERTIES INSTALL_RPATH "$ORIGIN/${to_libdir}")
install(TARGETS blockflow_python LIBRARY DESTINATION ${BLOCKFLOW_PYTHON_INSTALL_DIR}/blockflow)
install(FILES ${BLOCKFLOW_PYTHON_SOURCES} DESTINATION ${BLOCKFLOW_PYTHON_INSTALL_DIR}/blockflow)

# For the tests (tests/python): the interpreter and the package's directory.
set(BLOCKFLOW_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
set(BLOCKFLOW_PYTHON_PATH ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(BLOCKFLOW_PYTHON_INSTALL_DIR ${BLOCKFLOW_PYTHON_INSTALL_DIR} PARENT_SCOPE)
