// Maps a diagram's `type:` to a block descriptor and a factory, so that a
// controller is swapped by changing one word in a diagram.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/descriptor.h"

namespace blockflow {

struct BlockType {
  BlockDescriptor descriptor;
  BlockFactory factory;
};

class BlockRegistry {
 public:
  // Adds a type; throws std::invalid_argument if the name is taken or the
  // descriptor is malformed (a default that is not valid YAML, say).
  void Register(BlockDescriptor descriptor, BlockFactory factory);
  // The type, or nullptr.
  const BlockType* Find(const std::string& type) const;
  std::vector<std::string> TypeNames() const;

 private:
  std::map<std::string, BlockType> types_;
};

}  // namespace blockflow
