// Evaluates one block in isolation: fix its inputs, set its states, and
// read its outputs, derivatives and discrete updates (as Drake's
// FixInputPort does). Each input is driven by a fixed source, so the block
// sits in a real, checked Diagram with a real Context.
//
//   BlockHarness h(std::make_unique<Gain>("k", std::vector<double>{2.0}, 1));
//   h.SetInput("u", {3.0});
//   EXPECT_EQ(h.Output("y")[0], 6.0);
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blockflow/engine/block.h"
#include "blockflow/engine/context.h"
#include "blockflow/engine/diagram.h"

namespace blockflow {

class BlockHarness {
 public:
  explicit BlockHarness(std::unique_ptr<Block> block);

  const Block& block() const { return diagram_->block(index_); }
  Context& context() { return *context_; }

  void SetTime(double t) { context_->set_time(t); }
  void SetInput(const std::string& port, const std::vector<double>& value);
  void SetInput(int port, const std::vector<double>& value);
  void SetContinuousState(const std::vector<double>& x);
  void SetDiscreteState(const std::vector<double>& xd);
  std::vector<double> ContinuousState() const;
  std::vector<double> DiscreteState() const;

  std::vector<double> Output(const std::string& port);
  std::vector<double> Output(int port);
  std::vector<double> Derivatives();
  // The next discrete state; with `apply`, it also becomes the current one.
  std::vector<double> DiscreteUpdate(bool apply = false);

  // Modes (Block::UpdateModes). Unless FreezeModes() was called, Output()
  // and Derivatives() first set the modes from the inputs as a run does at
  // t = 0 (the state is left as set). Cross() hands the block a crossing
  // (+1, -1, 0 per function) as the simulator does, state changes kept.
  std::vector<double> ZeroCrossings();
  void Cross(const std::vector<int>& crossed);
  std::vector<double> Modes() const;
  void FreezeModes() { modes_frozen_ = true; }

 private:
  std::unique_ptr<Diagram> diagram_;
  std::unique_ptr<Context> context_;
  int index_ = 0;
  bool modes_frozen_ = false;
  void RefreshModes();
};

}  // namespace blockflow
