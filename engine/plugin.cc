#include "blockflow/engine/plugin.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

namespace blockflow {

namespace fs = std::filesystem;

void LoadPlugin(const std::string& path, BlockRegistry& registry, const SourceLoc& cited_from) {
  auto fail = [&](const std::string& message) {
    throw InputError(ErrorKind::kPlugin, cited_from, "plugin '" + path + "': " + message);
  };
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail("no such file");
  const std::string canonical = fs::canonical(path, ec).string();
  if (ec) fail("cannot resolve the path: " + ec.message());
  if (registry.HasPlugin(canonical)) return;

  // RTLD_NOW: a symbol the library lacks is an error here, not a crash in
  // the middle of a run. RTLD_LOCAL: two plugins do not see each other's
  // symbols. The handle is never closed (see plugin.h).
  void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    fail(std::string("cannot load it: ") + (why ? why : "dlopen failed"));
  }
  auto symbol = [&](const char* name) {
    dlerror();
    void* s = dlsym(handle, name);
    if (!s)
      fail(std::string("no entry point ") + name +
           "(): is it a blockflow plugin? Its source needs BLOCKFLOW_PLUGIN(registry) { ... } "
           "(engine/plugin.h)");
    return s;
  };
  auto abi_version = reinterpret_cast<int (*)()>(symbol(kPluginAbiVersionSymbol));
  const int version = abi_version();
  if (version != BLOCKFLOW_PLUGIN_ABI_VERSION)
    fail("it was built for plugin ABI " + std::to_string(version) + ", and this blockflow has ABI " +
         std::to_string(BLOCKFLOW_PLUGIN_ABI_VERSION) +
         ": rebuild it against this blockflow's headers and library");
  auto register_types =
      reinterpret_cast<void (*)(BlockRegistry&)>(symbol(kPluginRegisterSymbol));

  BlockRegistry types;
  try {
    register_types(types);
  } catch (const std::exception& e) {
    fail(std::string("its registration failed: ") + e.what());
  } catch (...) {
    fail("its registration threw something that is not a std::exception");
  }
  try {
    registry.AddPlugin(canonical, std::move(types));
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

}  // namespace blockflow
