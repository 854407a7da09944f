// A block: an immutable description of one computation in a diagram.
//
// A block declares everything about itself in its constructor: named input
// and output ports with their widths, which inputs each output reads
// directly (direct feedthrough), its continuous and discrete states, its
// numeric parameters and its sample time. Nothing about a block changes
// during a run. Everything that changes (time, states, held outputs,
// parameter values) lives in a Context, and blocks read it through the
// BlockContext view passed to their const Calc methods:
//
//   CalcOutput(c, port, y)        y = g(t, x, xd, u, p)      for one port
//   CalcDerivatives(c, xdot)      xdot = f(t, x, u, p)       continuous
//   CalcDiscreteUpdate(c, xd+)    xd+ = h(t, xd, u, p)       at a hit
//   CalcZeroCrossings(c, g)       g(t, x, u, p, mode)        zero crossings
//   UpdateModes(c, crossed, ...)  mode+, x+                  at a crossing
//   CalcMajorStepUpdate(c, a)     a+ = r(t, u, a)            at a major step
//
// Because blocks are immutable, two simulations of one diagram (two threads
// of a tuner) share the blocks and each owns a Context.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "blockflow/engine/constraint.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/param_spec.h"
#include "blockflow/engine/rhs_batch.h"
#include "blockflow/engine/sample_time.h"

namespace blockflow {

struct BlockDescriptor;
class BlockCode;

// The widest port a block may declare. A wider one is refused as bad input
// (std::invalid_argument) before anything of that size is allocated, so
// that a typing slip such as `width: 1e9` is an error, not a crash.
constexpr int kMaxPortWidth = 1 << 16;

// State that is not a vector of doubles (a random generator's state). A
// block that needs it allocates one per context.
class AbstractState {
 public:
  virtual ~AbstractState() = default;
  virtual std::unique_ptr<AbstractState> Clone() const = 0;
};

struct InputPortDecl {
  std::string name;
  int width = 1;
  bool optional = false;  // unconnected reads zero
};

struct OutputPortDecl {
  std::string name;
  int width = 1;
  std::vector<int> feedthrough;  // input ports this output reads directly
};

// How a block may join two discrete rates (docs/semantics.md#rate-transitions):
// a wire between blocks of different discrete rates is a direct rate
// crossing unless the block on one end is made for it.
enum class RateCrossing {
  kNone,        // its inputs come from its own rate
  kAny,         // a rate_transition: its input may come from any rate
  kFastToSlow,  // a zoh: its input may come from a faster rate (sampled at its hits)
  kSlowToFast,  // a unit_delay, a memory (no feedthrough): its output may feed a faster rate
};

struct ParameterDecl {
  std::string name;
  std::vector<double> value;  // the value the block was built with
  // What a value set in a context must satisfy: the rule of the spec it
  // was declared with, or of the descriptor's parameter of the same name
  // (see AdoptParameterRules).
  ValueRule rule;
};

// What a block's Calc methods see of the context: a cheap view, made for
// one call. Pointers stay valid for the duration of the call only.
class BlockContext {
 public:
  BlockContext(double time, const double* const* inputs, const double* x,
               const double* xd, const double* const* params,
               const AbstractState* abstract, const double* mode = nullptr,
               const double* run_constants = nullptr)
      : time_(time), inputs_(inputs), x_(x), xd_(xd), params_(params),
        abstract_(abstract), mode_(mode), run_constants_(run_constants) {}

  // The engine moves a view to another time and state vector (a solver
  // evaluation) without rebuilding it.
  void Rebind(double time, const double* x) {
    time_ = time;
    x_ = x;
  }

  double time() const { return time_; }
  // Input port `port`; its width is the port's declared width. An
  // unconnected optional input reads zeros.
  const double* input(int port) const { return inputs_[port]; }
  // Every input, by port: input(port) is inputs()[port].
  const double* const* inputs() const { return inputs_; }
  const double* continuous_state() const { return x_; }
  const double* discrete_state() const { return xd_; }
  // Numeric parameter `index` (in declaration order).
  const double* parameter(int index) const { return params_[index]; }
  // Every parameter, by index: parameter(index) is parameters()[index].
  const double* const* parameters() const { return params_; }
  double scalar_parameter(int index) const { return params_[index][0]; }
  const AbstractState* abstract_state() const { return abstract_; }
  // The block's modes (num_modes()), which change only in UpdateModes.
  const double* mode() const { return mode_; }
  // The block's run constants (num_run_constants()), which
  // CalcRunConstants computed from the parameters when the run started.
  const double* run_constants() const { return run_constants_; }

 private:
  double time_;
  const double* const* inputs_;
  const double* x_;
  const double* xd_;
  const double* const* params_;
  const AbstractState* abstract_;
  const double* mode_;
  const double* run_constants_;
};

class Block {
 public:
  virtual ~Block() = default;
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  const std::string& name() const { return decl_->name; }
  // The registry type ("gain"), used in messages.
  const std::string& type_name() const { return decl_->type_name; }

  int num_inputs() const { return static_cast<int>(decl_->inputs.size()); }
  int num_outputs() const { return static_cast<int>(decl_->outputs.size()); }
  const InputPortDecl& input(int i) const { return decl_->inputs[i]; }
  const OutputPortDecl& output(int i) const { return decl_->outputs[i]; }
  // Port index by name, or -1.
  int FindInput(const std::string& name) const;
  int FindOutput(const std::string& name) const;

  int num_continuous_states() const { return decl_->num_continuous_states; }
  int num_discrete_states() const { return decl_->num_discrete_states; }
  const SampleTime& sample_time() const { return decl_->sample_time; }

  int num_parameters() const { return static_cast<int>(decl_->parameters.size()); }
  const ParameterDecl& parameter(int i) const { return decl_->parameters[i]; }
  int FindParameter(const std::string& name) const;

  // True when the block's output changes with time even with its inputs
  // held (a step, a sine): such a block cannot be constant, and the
  // builder refuses a sample time that would make it so.
  bool time_varying() const { return decl_->time_varying; }
  // Which direct rate crossings the block makes deterministic.
  RateCrossing rate_crossing() const { return decl_->rate_crossing; }
  // The discrete rate its inputs must come from, or inherited for none
  // (the builder checks it: a rate_transition's input_sample_time).
  const SampleTime& input_sample_time() const { return decl_->input_sample_time; }

  // Gives each context parameter the rule (constraint, whole number) of the
  // descriptor's parameter of the same name. The loader calls it on every
  // block a registered factory makes, before the block joins a diagram.
  void AdoptParameterRules(const BlockDescriptor& descriptor);

  // Computes output `port` into y (its declared width).
  virtual void CalcOutput(const BlockContext& c, int port, double* y) const = 0;

  // Continuous blocks: xdot (num_continuous_states()).
  virtual void CalcDerivatives(const BlockContext& c, double* xdot) const;

  // The interpreter's batched form (engine/rhs_batch.h) of one solver
  // evaluation's calls of the block that come one after another in its
  // schedule: outputs ports[0..n), in that order, then, with `derivatives`,
  // the derivatives. One call then makes all of them. A block returns the
  // function that makes those calls as CalcOutput and CalcDerivatives
  // would, with what its item needs (from c's pointers, which hold for the
  // context's life); by default it has none, and the interpreter calls the
  // Calc methods.
  virtual RhsBatch RhsBatchFor(const BlockContext& c, const int* ports, int n, bool derivatives) const {
    (void)c, (void)ports, (void)n, (void)derivatives;
    return {};
  }

  // Discrete blocks at a hit: the next discrete state into xd_next
  // (num_discrete_states()); the current one is c.discrete_state(). A block
  // with abstract state may advance it here.
  virtual void CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                                  AbstractState* abstract) const;

  // Initial states, from the parameters in c. The default sets the states
  // to the parameters named by DeclareContinuousState/DeclareDiscreteState,
  // or to zero.
  virtual void SetInitialState(const BlockContext& c, double* x0, double* xd0,
                               AbstractState* abstract) const;

  // Run constants: numbers a block derives from its parameters once per
  // run (a transfer function's 1/den[0]), so that no evaluation recomputes
  // them. Parameters hold for a whole run (docs/semantics.md, "Initial
  // outputs"); the context calls CalcRunConstants before SetInitialState,
  // and c.run_constants() reads them in every Calc method.
  int num_run_constants() const { return decl_->num_run_constants; }
  virtual void CalcRunConstants(const BlockContext& c, double* k) const {}

  // The compiled form (docs/compiled.md): a block that has one writes, into
  // `code`, a call of its kernel (a function in a header of
  // blocks/kernels/, which its Calc method calls too) that computes output
  // `port`, or its derivatives, and returns true. A block without one
  // returns false, and the compiled schedule calls the Calc method instead.
  virtual bool EmitOutput(BlockCode& code, int port) const { return false; }
  virtual bool EmitDerivatives(BlockCode& code) const { return false; }

  virtual std::unique_ptr<AbstractState> AllocateAbstractState() const {
    return nullptr;
  }

  // Zero crossings (docs/semantics.md, "Zero crossings and modes"). A block
  // with a discontinuity declares functions g of its inputs, state and
  // modes whose sign changes where the discontinuity lies, and modes that
  // select its branch. Between two crossings the modes are frozen, so that
  // what the solver integrates is smooth; at a crossing the engine calls
  // UpdateModes and restarts the solver.
  int num_zero_crossings() const { return static_cast<int>(decl_->zc_directions.size()); }
  // Per function: +1 only rising crossings count, -1 falling, 0 both.
  const std::vector<int>& zero_crossing_directions() const { return decl_->zc_directions; }
  int num_modes() const { return decl_->num_modes; }
  // False when the block was built with `zero_crossing: false`: its
  // crossings are then found at the ends of solver intervals, not located.
  bool zero_crossing_located() const { return decl_->zc_located; }

  // The functions' values into g (num_zero_crossings()).
  virtual void CalcZeroCrossings(const BlockContext& c, double* g) const;
  // True when no function of the block can cross zero again in this run,
  // whatever follows c's time (a step source whose times have passed): a
  // fixed-step solver's compiled steps then need not evaluate them between
  // steps (docs/compiled.md). False unless a block knows better.
  virtual bool ZeroCrossingsSpent(const BlockContext& c) const {
    (void)c;
    return false;
  }
  // Sets the modes (and may change the block's continuous state x, a reset).
  // `crossed` has one entry per function: +1 it rose through zero, -1 it
  // fell, 0 it did not cross; it is nullptr once at t = 0, after the first
  // outputs, to set the modes from the signals.
  virtual void UpdateModes(const BlockContext& c, const int* crossed, double* mode,
                           double* x) const;

  // Major-step updates (docs/semantics.md, "Order of work"): a block that
  // records its inputs (a transport delay's history) declares them; the
  // simulator then calls CalcMajorStepUpdate after the outputs and the log
  // of a major step, with the inputs of that step, and the block advances
  // its abstract state. The block stays what its sample time makes it (a
  // continuous block stays continuous). Period 0: at every major step;
  // period > 0: at the times k * period only, which the simulator adds to
  // the major steps. A block whose outputs, as functions of time, jump at
  // its updates (a derivative's difference quotient starts afresh) makes
  // the simulator restart the solver after them, as a held output that
  // changed does (docs/semantics.md#restarts).
  bool has_major_step_update() const { return decl_->update_period >= 0.0; }
  double major_step_update_period() const { return decl_->update_period; }
  bool major_step_update_restarts_solver() const { return decl_->update_restarts; }
  virtual void CalcMajorStepUpdate(const BlockContext& c, AbstractState* abstract) const;

 protected:
  Block(std::string name, std::string type_name);

  // Widths are in [1, kMaxPortWidth]: below 1 is a logic_error (a bug of
  // the block), above the maximum an invalid_argument (bad input).
  int DeclareInputPort(std::string name, int width, bool optional = false);
  int DeclareOutputPort(std::string name, int width,
                        std::vector<int> feedthrough);
  // Declares n continuous states; their initial value is the parameter
  // `initial_parameter` (broadcast if scalar), or zero when it is -1.
  void DeclareContinuousState(int n, int initial_parameter = -1);
  void DeclareDiscreteState(int n, int initial_parameter = -1);
  // n run constants (see CalcRunConstants).
  void DeclareRunConstants(int n) { decl_->num_run_constants = n; }
  void DeclareSampleTime(SampleTime sample_time) { decl_->sample_time = sample_time; }
  // The output depends on time itself (see time_varying()).
  void DeclareTimeVarying() { decl_->time_varying = true; }
  // The block handles a change of discrete rate (see rate_crossing()).
  void DeclareRateCrossing(RateCrossing crossing) { decl_->rate_crossing = crossing; }
  void DeclareInputSampleTime(SampleTime rate) { decl_->input_sample_time = rate; }
  // Zero-crossing functions, one direction (+1, -1, 0) each, and modes;
  // `located` false finds crossings at interval ends only.
  void DeclareZeroCrossings(std::vector<int> directions, int num_modes, bool located = true);
  // Major-step updates at every major step (period 0) or at k * period.
  void DeclareMajorStepUpdate(double period = 0.0, bool restarts_solver = false);
  // A numeric parameter that lives in the context, so that a run may
  // override it without rebuilding the diagram. Returns its index.
  //
  // Declared by its spec (engine/param_spec.h), the parameter keeps the
  // spec's rule, which Context::SetParameter enforces, and the value is
  // checked here: every number against the rule, and, when `size` > 0,
  // its length: one value is broadcast to `size`, another count than 1 or
  // `size` is refused. `size_name` says what `size` is in that message:
  // "width" gives "has 2 values, expected 1 or width = 3", "3*width" gives
  // "... or 3*width = 6", a note in parentheses gives "... or 4 (rotors)".
  // A refusal is a ParameterError.
  int DeclareParameter(const ParamSpec& spec, std::vector<double> value, int size = 0,
                       std::string_view size_name = "width");
  int DeclareParameter(const ParamSpec& spec, double value) {
    return DeclareParameter(spec, std::vector<double>{value});
  }
  // The check of DeclareParameter alone, for a value the block keeps out of
  // the context (a motor lag of 0 has no state): the value, broadcast.
  std::vector<double> CheckedParameter(const ParamSpec& spec, std::vector<double> value,
                                       int size = 0, std::string_view size_name = "width") const;
  // Declared by name only (a plugin written before specs): no rule but
  // finiteness until the loader adopts its descriptor's.
  int DeclareParameter(std::string name, std::vector<double> value);
  // Refuses a parameter for a reason no rule states (den[0] == 0, lower
  // above upper): throws ParameterError(name(), type_name(), ...).
  [[noreturn]] void FailParameter(const ParamSpec& spec, ErrorKind kind,
                                  const std::string& problem) const;
  [[noreturn]] void FailParameter(const std::string& parameter, ErrorKind kind,
                                  const std::string& problem) const;

 private:
  // What a block declares is read when a diagram is built, not while it
  // runs: it lives out of line, so that a derived block's own members share
  // the cache line of its vtable pointer (large diagrams run out of cache).
  struct Declarations {
    std::string name;
    std::string type_name;
    std::vector<InputPortDecl> inputs;
    std::vector<OutputPortDecl> outputs;
    std::vector<ParameterDecl> parameters;
    int num_continuous_states = 0;
    int num_discrete_states = 0;
    int continuous_initial_parameter = -1;
    int discrete_initial_parameter = -1;
    int num_run_constants = 0;
    SampleTime sample_time = SampleTime::Inherited();
    bool time_varying = false;
    RateCrossing rate_crossing = RateCrossing::kNone;
    SampleTime input_sample_time = SampleTime::Inherited();
    std::vector<int> zc_directions;
    int num_modes = 0;
    bool zc_located = true;
    double update_period = -1.0;  // < 0: no major-step update
    bool update_restarts = false;
  };
  std::unique_ptr<Declarations> decl_;
};

}  // namespace blockflow
