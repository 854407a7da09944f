// Runs a Diagram: the scheduler of docs/semantics.md.
//
// Major steps are the hits t_k = offset + k * Ts of every discrete rate,
// computed from the integer k (never accumulated), merged when they
// coincide (|t_a - t_b| <= 1e-12 max(1, |t|)), plus t = 0, the logging
// times k * log_dt when a log_dt is set, the times k * period of the blocks
// whose major-step updates have a period, and t_end. At a major step t_k,
// in this order:
//   1. outputs of every block are computed in sorted (topological) order of
//      direct feedthrough: continuous blocks from their state at t_k,
//      discrete blocks with a hit at t_k from their inputs and discrete
//      state, blocks inheriting several rates at every major step; discrete
//      blocks without a hit hold their last output, constants never change;
//   2. the logger records its signals at t_k;
//   3. discrete blocks with a hit update their discrete state; then the
//      blocks that declare major-step updates (Block::CalcMajorStepUpdate:
//      a transport delay recording its input) update their abstract state
//      from the outputs of step 1, at every major step or at their own
//      times k * period;
//   4. the continuous solver restarts at t_k (CVodeReInit) and integrates to
//      the next major step with every non-continuous output held (zero-order
//      hold). By default the restart is skipped when no held output changed
//      at t_k, no mode changed and no block whose major-step updates
//      restart the solver (a derivative) updated, so that a step that only
//      logs, or where a transport delay only records, costs the solver nothing
//      (solver option `restart: always` restarts at every major step);
//      each right-hand-side evaluation recomputes the outputs of the
//      continuous blocks in sorted order, then their derivatives.
// Before the first major step every output is computed once at t = 0, so
// that a discrete block whose first hit comes later holds a defined value.
//
// Zero crossings (docs/semantics.md, "Zero crossings and modes"): the
// functions of blocks computed at every solver evaluation are located by
// the solver; at a crossing the run stops at its time t*, computes the
// continuous outputs there, lets each block whose function crossed update
// its modes (and reset its state), settles what that changes (a function
// of another block that jumps across zero there crossed too), records the
// event and restarts the solver at t*. The other functions (of blocks
// built with `zero_crossing: false`, or fed by held signals) are compared
// at the major steps. More than max_consecutive_crossings crossings at one
// time stop the run naming the block.
//
// Failures: an exception from a block, a solver failure, or an output or
// state that is not finite stops the run with a SimulationError that names
// the simulated time and the block (for a solver failure, the block whose
// state had the largest weighted local error). The log sink is finished
// with the reason, so every row recorded up to the failure is kept.
//
// One major step allocates no memory in steady state.
#pragma once

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "blockflow/engine/compiled.h"
#include "blockflow/engine/context.h"
#include "blockflow/engine/diagram.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulation_options.h"
#include "blockflow/solvers/ode_system.h"
#include "blockflow/solvers/solver_config.h"

namespace blockflow {

// A run that failed: at simulated time `time()`, in block `block()` ("" when
// no block can be blamed).
class SimulationError : public std::runtime_error {
 public:
  SimulationError(double time, std::string block, std::string message);
  double time() const { return time_; }
  const std::string& block() const { return block_; }
  const std::string& reason() const { return reason_; }

 private:
  double time_;
  std::string block_;
  std::string reason_;
};

class Simulator final : private OdeSystem {
 public:
  // The simulator keeps a reference to `diagram`, which must outlive it.
  // With no context given it creates one.
  Simulator(const Diagram& diagram, SimulationOptions options,
            std::unique_ptr<Context> context = nullptr);
  ~Simulator() override;

  Context& context() { return *context_; }
  const Context& context() const { return *context_; }
  const SimulationOptions& options() const { return options_; }

  // Signals to log, and where; set before Initialize(). The sink must
  // outlive the run.
  void SetLog(std::vector<PortRef> signals, LogSink* sink);
  // Where zero-crossing events go (none by default); set before Initialize().
  void SetEventLog(EventSink* events) { events_ = events; }
  // "block.port[i]" names of the logged columns.
  std::vector<std::string> LogColumns() const;

  // Resets states from the context's parameters, computes every output at
  // t = 0 and prepares the first major step.
  void Initialize();
  // Performs the next major step and integrates to the one after. Returns
  // false once the step at t_end has been done.
  bool StepOnce();
  // Initialize(), then steps until t_end; finishes the log. A simulator
  // may Run() many times (with new parameters in its context).
  void Run();

  double time() const { return t_major_; }
  long num_major_steps() const { return major_steps_; }
  // The solver's statistics; zero_crossings counts every event handled
  // (located or found at a major step).
  SolverStats solver_stats() const;
  std::string solver_notes() const { return solver_ ? solver_->notes() : std::string(); }

  // The compiled schedule in use (options().compiled, or UseCompiled), or
  // nullptr: the interpreter. With options().compiled, a run's Initialize
  // gets it (GetCompiledDiagram), inlining the parameters the context does
  // not hold tunable; and gets it again when a run starts with other values
  // of those (docs/compiled.md#inlined-parameters).
  const CompiledDiagram* compiled() const { return compiled_.get(); }
  // Runs with `compiled` (a library loaded for this diagram), or the
  // interpreter when nullptr. A run that starts with other values than
  // the ones `compiled` inlines fails with std::invalid_argument, unless
  // options().compiled lets the simulator compile the diagram again.
  void UseCompiled(std::shared_ptr<const CompiledDiagram> compiled);

 private:
  int size() const override;
  void CalcRhs(double t, const double* x, double* xdot) override;
  int num_zero_crossings() const override { return static_cast<int>(located_.size()); }
  const int* zero_crossing_directions() const override { return located_directions_.data(); }
  void CalcZeroCrossings(double t, const double* x, double* g) override;
  long CompiledSteps(const char* method, double t0, double h, long steps, double* x, StepHook after_step,
                     void* context, bool* stopped) override;

  // kCrossings: what a solver's zero-crossing evaluation needs only.
  enum class Pass { kInitial, kMajor, kEvent, kCrossings };
  // From the context's continuous state, or from x (a solver's) when given.
  void ComputeOutputs(double t, Pass pass, const double* x = nullptr);
  // Zero crossings.
  void BuildZeroCrossings();
  void BuildCrossingCalls();
  void EvaluateZeroCrossings(double t, const double* x, double* g);
  void InitializeModes();
  // Handles the crossings in crossed_ at t, and those they cause; true
  // when a block's modes or state may have changed.
  bool Settle(double t, Pass pass);
  // Marks in crossed_ the functions (of blocks not in `skip`) whose sign
  // changed from `before` to `after`; true when one did.
  bool Compare(const double* before, const double* after, bool located_too);
  Advance Integrate(double t_next, double* x);
  // Fails the run at t when an output (with `outputs`) or a continuous
  // state is not finite.
  void CheckFinite(double t, bool outputs = true);
  double NextMajorTime() const;
  // Compares the held (discrete, inherited) outputs with their values at the
  // last restart; true when one changed.
  bool HeldOutputsChanged();
  // Conditional subsystems (docs/semantics.md, "Enabled and triggered
  // subsystems"). A block is gated when its group does not run now.
  bool Gated(int block) const {
    const int g = diagram_.layout(block).group;
    return g >= 0 && !group_active_[g];
  }
  // Reads the control blocks' modes after they changed: enables and
  // disables groups, resets and sets up the blocks of a group enabled again,
  // runs the triggered groups with a new trigger. True when one changed.
  bool ApplyGroupChanges(double t, Pass pass);
  void RunTriggered(int group, double t);
  // What a solver evaluation calls, without the gated blocks (whose states
  // are frozen: zero derivatives).
  void RebuildRhsCalls();
  bool InGroup(int block, int group) const;
  [[noreturn]] void Fail(double t, int block, const std::string& message);

  // One output port (port >= 0) or one block's derivatives (port < 0) to
  // compute, with everything the call needs laid out flat, so that an
  // evaluation walks one array.
  struct Call {
    const Block* block;
    int port;
    int block_index;
    EvalClass eval_class;
    int rate;
    int x_offset;
    double* y;  // the output buffer (outputs)
    BlockContext view;
    int group;  // the block's conditional subsystem, or -1
  };
  void BuildCalls();
  // The compiled schedule's way back into the interpreter: call `k` of
  // rhs_all_.
  static void Interpret(void* simulator, int k, double t, const double* x, double* xdot);

  const Diagram& diagram_;
  SimulationOptions options_;
  std::unique_ptr<Context> context_;
  std::vector<Call> major_calls_;  // every output, in sorted order
  // A solver evaluation: Diagram::rhs_outputs() in order, each block's
  // derivatives right after the last of those outputs it reads (or its
  // own), so that one pass computes a block's outputs and derivatives
  // together.
  // Lean records for that hot loop, the views (one per block, shared by its
  // output and derivative calls) apart.
  struct RhsCall {
    const Block* block;
    int port;  // -1: derivatives; -2: zero derivatives (a gated block's)
    int view;  // into rhs_views_
    double* y;
  };
  // One call of a solver evaluation through the block's Calc methods (the
  // interpreter's, or the compiled schedule's way back into it).
  void RunRhsCall(const RhsCall& call, double t, const double* x, double* xdot) {
    BlockContext& view = rhs_views_[call.view];
    const int offset = rhs_x_offsets_[call.view];
    view.Rebind(t, x + offset);
    if (call.port >= 0) {
      call.block->CalcOutput(view, call.port, call.y);
    } else if (call.port == -1) {
      call.block->CalcDerivatives(view, xdot + offset);
    } else {
      std::fill_n(xdot + offset, call.block->num_continuous_states(), 0.0);
    }
  }
  std::vector<RhsCall> rhs_all_;  // every call, gated or not, in the schedule's order
  // The interpreter's program (engine/rhs_batch.h), built from units: a
  // unit is calls [first, first + count) of rhs_all_, all of one block;
  // with fn, they are made by one batched call of its item.
  struct RhsUnit {
    int first, count;
    RhsBatchFn fn;
    RhsItem item;
  };
  std::vector<RhsUnit> rhs_units_;
  // What an evaluation runs, rebuilt without the gated blocks (whose
  // states are frozen: zero derivatives) when a group changes: ops in
  // order, each fn over items [first, first + count) of rhs_items_, or,
  // without fn, calls [first, first + count) of rhs_calls_.
  struct RhsOp {
    RhsBatchFn fn;
    int first, count;
  };
  std::vector<RhsOp> rhs_program_;
  std::vector<RhsItem> rhs_items_;
  std::vector<RhsCall> rhs_calls_;
  std::vector<BlockContext> rhs_views_;
  std::vector<int> rhs_x_offsets_;
  std::vector<int> rhs_blocks_;
  std::unique_ptr<ContinuousSolver> solver_;
  std::shared_ptr<const CompiledDiagram> compiled_;
  bool compile_failed_ = false;  // options_.compiled, but it could not be had (warned)
  std::vector<double> compiled_work_;  // the compiled ode4 loop's, 6 per state
  // Every located crossing function's block says it is spent
  // (Block::ZeroCrossingsSpent), as of the interval's start: the compiled
  // steps check none between steps.
  bool crossings_spent_ = false;
  // At a run's start: compiled_ is one that holds the context's values.
  void PrepareCompiled();
  BlockflowFrame frame_{};

  // Zero crossings: the blocks that declare them, in sorted order.
  struct ZcBlock {
    int block;
    int g_offset, g_size;  // into g_ref_
    bool located;          // the solver locates its functions
  };
  std::vector<ZcBlock> zc_blocks_;
  std::vector<int> zc_of_g_;              // per function: index into zc_blocks_
  std::vector<int> g_directions_;         // per function
  std::vector<int> located_;              // the located functions (indices into g_ref_)
  std::vector<int> located_directions_;
  std::vector<double> g_ref_, g_now_, g_solver_;
  std::vector<int> crossed_;
  std::vector<int> crossed_at_t_;         // what crossed at the time Settle handles
  std::vector<char> handled_;             // per zc block, in one round of Settle
  std::vector<Call> continuous_calls_;    // the continuous outputs, in sorted order
  std::vector<Call> crossing_calls_;      // those the located functions read, directly or through feedthrough
  EventSink* events_ = nullptr;
  long events_handled_ = 0;
  long consecutive_ = 0;                  // crossings in a row at one time
  double last_event_time_ = 0.0;

  std::vector<PortRef> log_signals_;
  LogSink* sink_ = nullptr;
  std::vector<double> log_row_;
  std::vector<double> xd_scratch_;
  // Conditional subsystems: whether each group runs now (a triggered group
  // runs only inside RunTriggered), the trigger count it last ran at, the
  // calls of each triggered group in sorted order (with whether the call is
  // the block's first, where its modes are set), and the groups just
  // enabled (reserved: no allocation at a change).
  std::vector<char> group_active_;
  std::vector<double> group_trigger_count_;
  struct TriggeredCall {
    Call call;
    bool set_modes;
  };
  std::vector<std::vector<TriggeredCall>> triggered_calls_;
  std::vector<int> entering_;
  std::vector<int> located_block_;  // per located function: its block
  std::vector<std::pair<int, int>> held_ranges_;  // (offset, width) in the output buffer
  std::vector<double> held_snapshot_;
  bool solver_started_ = false;
  // Blocks with major-step updates (Block::DeclareMajorStepUpdate).
  struct MajorStepUpdate {
    int block;
    double period;   // 0: every major step
    long long next;  // period > 0: index k of the next update, at k * period
  };
  std::vector<MajorStepUpdate> updates_;
  std::vector<char> rate_hit_;
  std::vector<long long> next_hit_;  // per rate: index k of the next hit
  long long next_log_ = 0;
  double t_major_ = 0.0;
  long major_steps_ = 0;
  bool initialized_ = false;
  bool finished_ = false;
  int current_block_ = -1;  // for blaming a block when something throws
  double eval_time_ = 0.0;  // the time of the evaluation in progress
};

}  // namespace blockflow
