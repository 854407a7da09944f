// A plugin built for another plugin ABI: blockflow must refuse it without
// calling its registration, which would crash the program.
#include <cstdlib>

#include "blockflow/engine/plugin.h"

BLOCKFLOW_PLUGIN_EXPORT int blockflow_plugin_abi_version() { return BLOCKFLOW_PLUGIN_ABI_VERSION + 1; }

BLOCKFLOW_PLUGIN_EXPORT void blockflow_register_plugin(blockflow::BlockRegistry&) { std::abort(); }
