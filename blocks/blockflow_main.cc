// The `blockflow` program: the command line of engine/cli with the built-in
// block library (plugins add to it with --plugin). It lives in blocks/, the
// one room that may name both, so that engine/ never includes blocks/
// (docs/layout.md).
#include "blockflow/blocks/register.h"
#include "blockflow/engine/cli/program.h"

int main(int argc, char** argv) {
  return blockflow::BlockflowMain(argc, argv, blockflow::BuiltinBlockRegistry());
}
