// A plugin whose loading is visible: when it is loaded, a static
// constructor creates the file named by $BLOCKFLOW_TEST_MARKER, as any
// library's constructors run when it is loaded, before any check. The tests
// of consent check that the file never appears without it.
#include <cstdlib>
#include <fstream>

#include "blockflow/engine/plugin.h"

namespace {

struct Marker {
  Marker() {
    if (const char* path = std::getenv("BLOCKFLOW_TEST_MARKER")) std::ofstream(path) << "loaded\n";
  }
} marker;

}  // namespace

BLOCKFLOW_PLUGIN(registry) {}
