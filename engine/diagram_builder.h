// Builds an immutable Diagram from blocks and connections.
//
//   DiagramBuilder builder;
//   auto* k = builder.AddBlock(std::make_unique<Gain>("k", 2.0));
//   builder.Connect("src.y", "k.u");
//   std::unique_ptr<Diagram> d = builder.Build();
//
// Build() checks the whole diagram at once and throws one InputError with
// every problem: duplicate names, unknown blocks and ports (suggesting the
// closest name), width mismatches, inputs driven twice or not at all,
// sample times that cannot be resolved, and algebraic loops (naming every
// block of each cycle). Each problem cites the SourceLoc given with the
// block or connection, so errors found late still point into the file.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/diagram.h"

namespace blockflow {

class DiagramBuilder {
 public:
  DiagramBuilder() = default;
  DiagramBuilder(const DiagramBuilder&) = delete;
  DiagramBuilder& operator=(const DiagramBuilder&) = delete;

  // Takes ownership; returns a plain pointer that stays valid in the diagram.
  template <class B>
  B* AddBlock(std::unique_ptr<B> block, SourceLoc loc = {}) {
    B* raw = block.get();
    index_.emplace(raw->name(), static_cast<int>(blocks_.size()));
    blocks_.push_back({std::move(block), std::move(loc)});
    return raw;
  }

  // Connects an output port to an input port, by block and port names.
  void Connect(std::string from_block, std::string from_port,
               std::string to_block, std::string to_port, SourceLoc loc = {});
  // The same, written "block.port".
  void Connect(const std::string& from, const std::string& to,
               SourceLoc loc = {});

  int num_blocks() const { return static_cast<int>(blocks_.size()); }
  // The block with this name, or nullptr.
  const Block* FindBlock(const std::string& name) const;

  // Checks everything and returns the diagram; the builder is empty after.
  std::unique_ptr<Diagram> Build();

 private:
  struct Entry {
    std::unique_ptr<Block> block;
    SourceLoc loc;
  };
  struct Wire {
    std::string from_block, from_port, to_block, to_port;
    SourceLoc loc;
  };

  std::vector<Entry> blocks_;
  std::unordered_map<std::string, int> index_;  // the first block of each name
  std::vector<Wire> wires_;
};

}  // namespace blockflow
