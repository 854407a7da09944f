// An immutable, checked diagram: blocks, their wiring, the evaluation order
// and the layout of every state, output and parameter in a Context.
//
// Made by DiagramBuilder::Build(), which has already checked everything;
// nothing here changes afterwards, so one Diagram may be simulated by many
// threads at once, each with its own Context.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/sample_time.h"

namespace blockflow {

class Context;

struct PortRef {
  int block = -1;
  int port = -1;
  friend bool operator==(const PortRef& a, const PortRef& b) {
    return a.block == b.block && a.port == b.port;
  }
};

// How the scheduler treats a block's outputs once sample times are resolved.
enum class EvalClass {
  kConstant,    // computed once, at initialisation
  kDiscrete,    // computed at the hits of its rate, held in between
  kHeld,        // computed at every major step, held in between (inherited
                // from several discrete rates)
  kContinuous,  // computed at every major step and every solver evaluation
};

struct BlockLayout {
  EvalClass eval_class = EvalClass::kConstant;
  SampleTime resolved_sample_time;
  int rate = -1;  // index into Diagram::rates() for kDiscrete
  int x_offset = 0, x_size = 0;
  int xd_offset = 0, xd_size = 0;
  int k_offset = 0, k_size = 0;  // run constants (Block::num_run_constants)
  int mode_offset = 0;           // into the modes (Block::num_modes)
  int input_begin = 0;  // into the flattened input-source table
  int param_begin = 0;  // into the flattened parameter table
  std::vector<int> output_offsets;  // into the output buffer
  SourceLoc loc;
  int group = -1;  // the conditional subsystem it lies in (Diagram::groups()), or -1
};

// A conditionally executed subsystem (docs/semantics.md, "Enabled and
// triggered subsystems"): blocks that run only while a control block says
// so. The control block's first mode is the condition: enabled while it is
// > 0 (an enabled subsystem), or the number of triggers so far (a triggered
// subsystem, which runs once at each new one).
struct BlockGroup {
  enum class Kind { kEnabled, kTriggered };
  Kind kind = Kind::kEnabled;
  std::string control;        // the control block's name (given to the builder)
  int parent = -1;            // the group this one lies in, or -1
  bool reset_states = false;  // enabled: states return to their initial values when enabled again
  // Filled by DiagramBuilder::Build(): the control block's index, and the
  // blocks of this group and of the groups inside it, in index order.
  int control_block = -1;
  std::vector<int> members;
};

class Diagram {
 public:
  int num_blocks() const { return static_cast<int>(blocks_.size()); }
  const Block& block(int i) const { return *blocks_[i]; }
  const BlockLayout& layout(int i) const { return layouts_[i]; }
  // Block index by name, or -1.
  int FindBlock(const std::string& name) const;

  // Output ports of every block, in the order they are computed: every
  // direct-feedthrough dependency comes first (docs/semantics.md, step 1).
  const std::vector<PortRef>& sorted_outputs() const { return sorted_outputs_; }
  // What a solver evaluation recomputes: the continuous-class outputs that
  // a continuous state's derivative reads, directly or through direct
  // feedthrough, in sorted order. Other continuous outputs change only what
  // is computed at major steps, where every output is recomputed.
  const std::vector<PortRef>& rhs_outputs() const { return rhs_outputs_; }
  // Blocks with continuous states, and blocks with discrete states.
  const std::vector<int>& continuous_state_blocks() const {
    return continuous_state_blocks_;
  }
  const std::vector<int>& discrete_blocks() const { return discrete_blocks_; }

  // The conditional subsystems; a block's own is layout(b).group. A
  // group's parent comes before it.
  const std::vector<BlockGroup>& groups() const { return groups_; }

  // The distinct discrete rates, in order of first appearance.
  const std::vector<SampleTime>& rates() const { return rates_; }

  int num_continuous_states() const { return num_continuous_states_; }
  int num_discrete_states() const { return num_discrete_states_; }
  int output_buffer_size() const { return output_buffer_size_; }
  int num_parameter_values() const { return num_parameter_values_; }
  int num_run_constants() const { return num_run_constants_; }
  int num_modes() const { return num_modes_; }

  // Offset in the output buffer of an output port, and of what drives an
  // input port (the zero region for an unconnected optional input).
  int OutputOffset(PortRef out) const {
    return layouts_[out.block].output_offsets[out.port];
  }
  int InputSourceOffset(int block, int port) const {
    return input_sources_[layouts_[block].input_begin + port];
  }
  // The output that drives an input, or {-1, -1} when unconnected.
  PortRef Driver(int block, int port) const {
    return drivers_[layouts_[block].input_begin + port];
  }
  int ParameterOffset(int block, int param) const {
    return param_offsets_[layouts_[block].param_begin + param];
  }
  // The block that owns continuous state index i (for solver messages).
  int BlockOfContinuousState(int i) const;

  // A new context with every state and parameter at its initial value.
  std::unique_ptr<Context> CreateContext() const;

 private:
  friend class DiagramBuilder;
  Diagram() = default;

  std::vector<std::unique_ptr<Block>> blocks_;
  std::unordered_map<std::string, int> index_;
  std::vector<BlockLayout> layouts_;
  std::vector<PortRef> sorted_outputs_;
  std::vector<PortRef> rhs_outputs_;
  std::vector<int> continuous_state_blocks_;
  std::vector<int> discrete_blocks_;
  std::vector<SampleTime> rates_;
  std::vector<BlockGroup> groups_;
  std::vector<int> input_sources_;
  std::vector<PortRef> drivers_;
  std::vector<int> param_offsets_;
  int num_continuous_states_ = 0;
  int num_discrete_states_ = 0;
  int output_buffer_size_ = 0;  // includes the zero region at the end
  int zero_region_offset_ = 0;
  int num_parameter_values_ = 0;
  int num_run_constants_ = 0;
  int num_modes_ = 0;
};

}  // namespace blockflow
