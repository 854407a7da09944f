// Block types from shared libraries: plugins, loaded with dlopen.
//
// A plugin is a shared library (a CMake MODULE linked against
// blockflow::engine) that registers its block types through one entry
// point, written with the BLOCKFLOW_PLUGIN macro:
//
//   #include "blockflow/engine/plugin.h"
//
//   BLOCKFLOW_PLUGIN(registry) {
//     registry.Register(SuperTwisting::Describe(), &SuperTwisting::Make);
//   }
//
// The macro defines two C functions:
//
//   int  blockflow_plugin_abi_version(void);   returns the BLOCKFLOW_PLUGIN_ABI_VERSION
//                                              the plugin was compiled with
//   void blockflow_register_plugin(blockflow::BlockRegistry& registry);
//
// blockflow reads the version first and refuses a plugin built for another
// ABI before it calls anything else in it. The entry point registers into
// a registry of its own; its types join the program's registry only when
// every one of them is new, so a plugin that fails (throws, or registers a
// type that exists) adds nothing.
//
// A diagram names its plugins under a top-level `plugins:` list (paths
// relative to the diagram file), and `blockflow run --plugin PATH` loads
// one too; either way they are loaded before the diagram's blocks are
// resolved. A library is loaded once per registry, however often it is
// named, and never unloaded: the blocks it makes run its code until the
// program ends.
#pragma once

#include <string>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/registry.h"

// The version of what a plugin and the engine share: the layout of Block,
// BlockContext, BlockDescriptor, BlockArgs and BlockRegistry, and the entry
// point's signature. It changes whenever one of them changes.
#define BLOCKFLOW_PLUGIN_ABI_VERSION 5

#define BLOCKFLOW_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

// Opens a plugin's entry point: BLOCKFLOW_PLUGIN(registry) { ... }.
#define BLOCKFLOW_PLUGIN(registry)                                                   \
  BLOCKFLOW_PLUGIN_EXPORT int blockflow_plugin_abi_version() {                       \
    return BLOCKFLOW_PLUGIN_ABI_VERSION;                                             \
  }                                                                                  \
  BLOCKFLOW_PLUGIN_EXPORT void blockflow_register_plugin(::blockflow::BlockRegistry& registry)

namespace blockflow {

// The entry points' names, as dlsym looks them up.
constexpr const char* kPluginAbiVersionSymbol = "blockflow_plugin_abi_version";
constexpr const char* kPluginRegisterSymbol = "blockflow_register_plugin";

// Loads the plugin at `path` (a file name without a directory is looked up
// in the working directory, not the library search path) and adds its
// block types to `registry`; does nothing when the registry already has
// it. Throws InputError (ErrorKind::kPlugin) citing `cited_from` (the
// diagram's `plugins:` entry, or "--plugin PATH") when the library is
// missing or not a library, lacks an entry point, was built for another
// ABI, throws while registering, or registers a type that exists.
void LoadPlugin(const std::string& path, BlockRegistry& registry, const SourceLoc& cited_from);

}  // namespace blockflow
