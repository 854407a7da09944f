#!/usr/bin/env bash
# install_test.sh STEP BUILD_DIR WORK_DIR SOURCE_DIR CXX [CXX_FLAGS]
# The steps of the install tests (tests/install/CMakeLists.txt), which share
# one installed copy in WORK_DIR/prefix:
#   install   cmake --install BUILD_DIR into it, afresh, and check what it holds
#   consumer  build tests/install/consumer against it, run it, and run the
#             diagram test it registers with blockflow_add_diagram_test
#   plugin    build examples/plugin against it, and run its diagram's test
#             with the installed program (the diagram names the plugin
#             under plugins:, relative to itself)
#   python    import the installed Python module (PYTHONPATH set to the
#             prefix's site-packages, BLOCKFLOW_PYTHON_DIR) with the
#             interpreter it was built for (BLOCKFLOW_PYTHON), from outside
#             the trees, and run a diagram with it
set -eu
step="$1" build="$2" work="$3" source="$4" cxx="$5" flags="${6:-}"
prefix="$work/prefix"

# Configures and builds an out-of-tree project against the installed copy,
# afresh.
build_against_prefix() {
  rm -rf "$2"
  cmake -S "$1" -B "$2" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
    -DCMAKE_MODULE_LINKER_FLAGS="$flags" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON > "$2.log" 2>&1 ||
    { cat "$2.log"; exit 1; }
  cmake --build "$2" >> "$2.log" 2>&1 || { cat "$2.log"; exit 1; }
  # It must use the installed package, not the build tree.
  grep -q "blockflow_DIR:PATH=$prefix/" "$2/CMakeCache.txt" ||
    { echo "$1 did not find blockflow in $prefix"; grep blockflow_DIR "$2/CMakeCache.txt"; exit 1; }
}

case "$step" in
  install)
    rm -rf "$prefix"
    cmake --install "$build" --prefix "$prefix" > "$work/install.log"
    for f in bin/blockflow lib/libblockflow_engine.so include/blockflow/engine/block.h \
             include/blockflow/engine/plugin.h include/blockflow/blocks/quadrotor/smc.h \
             include/blockflow/solvers/solver_config.h share/blockflow/diagrams/fig3_smc_leso.yaml \
             share/blockflow/diagrams/channel.yaml lib/cmake/blockflow/blockflowConfig.cmake \
             lib/cmake/blockflow/blockflowConfigVersion.cmake lib/cmake/blockflow/blockflowTargets.cmake \
             lib/cmake/blockflow/blockflowDiagramTest.cmake; do
      [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
    done
    for f in include/blockflow/engine/load/raw.h include/blockflow/engine/load/values.h \
             include/blockflow/engine/study/study_file.h include/blockflow/engine/cli; do
      [ ! -e "$prefix/$f" ] || { echo "installed, but internal: $f"; exit 1; }
    done
    # The installed program runs from anywhere, with the installed library.
    (cd / && "$prefix/bin/blockflow" check "$prefix/share/blockflow/diagrams/fig3_smc_leso_channels.yaml")
    ldd "$prefix/bin/blockflow" | grep -q "libblockflow_engine.so.* => $prefix/" ||
      { echo "the installed program does not use the installed library:"; ldd "$prefix/bin/blockflow"; exit 1; }
    ;;
  python)
    site="$prefix/${BLOCKFLOW_PYTHON_DIR:?}"
    [ -e "$site/blockflow/__init__.py" ] || { echo "not installed: $site/blockflow/__init__.py"; exit 1; }
    (cd / && PYTHONPATH="$site" "${BLOCKFLOW_PYTHON:?}" -c "
import blockflow
assert blockflow.__file__.startswith('$site/'), blockflow.__file__
r = blockflow.load('$prefix/share/blockflow/diagrams/fig3_smc_leso.yaml').run(t_end=0.5)
assert r.stop_reason == 't_end' and r['plant.angles'].shape[1] == 3
print('imported', blockflow.__file__)")
    ldd "$site"/blockflow/_blockflow*.so | grep -q "libblockflow_engine.so.* => $prefix/" ||
      { echo "the installed module does not use the installed library:"; ldd "$site"/blockflow/_blockflow*.so; exit 1; }
    ;;
  consumer)
    build_against_prefix "$source/tests/install/consumer" "$work/consumer"
    "$work/consumer/consumer"
    # Its diagram test, registered by the installed blockflow_add_diagram_test.
    (cd "$work/consumer" && ctest --output-on-failure)
    ;;
  plugin)
    # A copy of the example next to its build directory, as a user has it.
    mkdir -p "$work/plugin"
    cp "$source/examples/plugin/fig3_super_twisting.yaml" "$source/examples/plugin/fig3_super_twisting.test.yaml" \
       "$work/plugin/"
    build_against_prefix "$source/examples/plugin" "$work/plugin/build"
    "$prefix/bin/blockflow" blocks super_twisting --plugin "$work/plugin/build/libblockflow_super_twisting.so"
    "$prefix/bin/blockflow" test "$work/plugin/fig3_super_twisting.test.yaml" --allow-plugins
    ;;
  *)
    echo "unknown step '$step'"; exit 2 ;;
esac
