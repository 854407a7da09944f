// libFuzzer target: the bytes -> one harness of fuzz_input.h, chosen when
// the target is built (BLOCKFLOW_FUZZ_TARGET: loader, overlay, sweep, tune,
// test_file or csv; the program is <name>_fuzzer).
//
// Built only with -DBLOCKFLOW_FUZZ=ON (`make fuzz`). Bad input must end in
// an InputError (or ReadCsv's std::runtime_error), a failing run in a
// SimulationError or Interrupted; any other exception, a sanitizer report,
// a timeout or running out of memory is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "blockflow/blocks/register.h"
#include "blockflow/tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const blockflow::BlockRegistry registry = blockflow::BuiltinBlockRegistry();
  static const blockflow::fuzz::Target& target = blockflow::fuzz::FindTarget(BLOCKFLOW_FUZZ_TARGET);
  target.run(std::string(reinterpret_cast<const char*>(data), size), registry);
  return 0;
}
