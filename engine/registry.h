// Maps a diagram's `type:` to a block descriptor and a factory, so that a
// controller is swapped by changing one word in a diagram.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "blockflow/engine/descriptor.h"

namespace blockflow {

struct BlockType {
  BlockDescriptor descriptor;
  BlockFactory factory;
  std::string plugin;  // the library that registered it; empty for a built-in type
};

class BlockRegistry {
 public:
  // Adds a type; throws std::invalid_argument if the name is taken or the
  // descriptor is malformed (a default that is not valid YAML, say). The
  // registered factory turns a ParameterError of the block it makes into
  // an InputError of the error's kind at the parameter's place in the
  // diagram file (BlockArgs::Fail).
  void Register(BlockDescriptor descriptor, BlockFactory factory);
  // The type, or nullptr.
  const BlockType* Find(const std::string& type) const;
  std::vector<std::string> TypeNames() const;

  // Moves every type of `other` into this registry as types of the plugin
  // `plugin` (its canonical path), and records that the plugin is loaded.
  // Throws std::invalid_argument, changing nothing, when a name is taken.
  void AddPlugin(const std::string& plugin, BlockRegistry other);
  bool HasPlugin(const std::string& plugin) const { return plugins_.count(plugin) > 0; }

 private:
  std::map<std::string, BlockType> types_;
  std::set<std::string> plugins_;
};

}  // namespace blockflow
