// libFuzzer target: YAML text -> LoadDiagramFromString -> a short run.
//
// Built only with -DBLOCKFLOW_FUZZ=ON (`make fuzz`). Bad input must end in
// an InputError, a failing run in a SimulationError; any other exception,
// a sanitizer report, a timeout or running out of memory is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "blockflow/blocks/register.h"
#include "blockflow/tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const blockflow::BlockRegistry registry = blockflow::BuiltinBlockRegistry();
  blockflow::fuzz::LoadAndRun(std::string(reinterpret_cast<const char*>(data), size), registry);
  return 0;
}
