#include "blockflow/engine/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "blockflow/engine/files.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/solvers/step_crossings.h"

namespace blockflow {

namespace {
std::string FormatTime(double t) {
  std::ostringstream os;
  os.precision(10);
  os << t;
  return os.str();
}
}  // namespace

SimulationError::SimulationError(double time, std::string block, std::string message)
    : std::runtime_error("simulation failed at t = " + FormatTime(time) + " s" +
                         (block.empty() ? "" : " in block '" + block + "'") + ": " +
                         message),
      time_(time), block_(std::move(block)), reason_(std::move(message)) {}

Simulator::Simulator(const Diagram& diagram, SimulationOptions options,
                     std::unique_ptr<Context> context)
    : diagram_(diagram), options_(options), context_(std::move(context)) {
  options_.Validate();
  if (std::vector<SimulationProblem> problems = CheckSimulation(diagram, options_); !problems.empty())
    throw std::invalid_argument(
        (problems[0].block >= 0 ? "block '" + diagram.block(problems[0].block).name() + "': " : std::string()) +
        problems[0].message);
  if (!context_) context_ = diagram.CreateContext();
  if (&context_->diagram() != &diagram)
    throw std::invalid_argument("Simulator: the context belongs to another diagram");
  if (diagram.rates().empty() && options_.log_dt == 0.0) {
    // A purely continuous diagram has no sample hits to log at; log at a
    // round step that gives between 500 and 5000 rows.
    options_.log_dt = std::pow(10.0, std::floor(std::log10(options_.t_end / 500.0)));
  }
  BuildCalls();
  BuildZeroCrossings();
  if (diagram.num_continuous_states() > 0) solver_ = MakeSolver(options_.solver, *this);
  for (const auto& [id, param] : options_.tunable_parameters) {
    const int b = diagram.FindBlock(id);
    const int p = b >= 0 ? diagram.block(b).FindParameter(param) : -1;
    if (p < 0) throw std::invalid_argument("Simulator: no parameter " + id + "." + param + " to hold tunable");
    context_->DeclareTunable(b, p);
  }
  frame_.outputs = context_->mutable_output_buffer();
  frame_.parameters = context_->parameter_buffer();
  frame_.constants = context_->run_constant_buffer();
  frame_.discrete_states = context_->discrete_state().data();
  frame_.modes = context_->modes().data();
  frame_.group_active = group_active_.data();
  frame_.simulator = this;
  frame_.interpret = &Simulator::Interpret;
  xd_scratch_.assign(diagram.num_discrete_states(), 0.0);
  int held_size = 0;
  for (const PortRef& p : diagram.sorted_outputs()) {
    EvalClass e = diagram.layout(p.block).eval_class;
    if (e != EvalClass::kDiscrete && e != EvalClass::kHeld) continue;
    const int w = diagram.block(p.block).output(p.port).width;
    held_ranges_.push_back({diagram.OutputOffset(p), w});
    held_size += w;
  }
  held_snapshot_.assign(held_size, 0.0);
  rate_hit_.assign(diagram.rates().size(), 0);
  next_hit_.assign(diagram.rates().size(), 0);
  for (int b = 0; b < diagram.num_blocks(); ++b)
    if (diagram.block(b).has_major_step_update())
      updates_.push_back({b, diagram.block(b).major_step_update_period(), 0});
}

Simulator::~Simulator() = default;

void Simulator::UseCompiled(std::shared_ptr<const CompiledDiagram> compiled) { compiled_ = std::move(compiled); }

void Simulator::PrepareCompiled() {
  if (compiled_ && compiled_->inlined.Matches(*context_)) return;
  if (!options_.compiled) {
    if (compiled_)
      throw std::invalid_argument("Simulator: the compiled library " + compiled_->path +
                                  " inlines parameters that this run changes");
    return;
  }
  if (!solver_ || (compile_failed_ && !compiled_)) return;
  compiled_ = GetCompiledDiagram(diagram_, CompilerSettings::Default(), context_.get());
  compile_failed_ = compiled_ == nullptr;
}

long Simulator::CompiledSteps(const char* method, double t0, double h, long steps, double* x, StepHook after_step,
                              void* context, bool* stopped) {
  if (!compiled_ || !compiled_->ode4 || std::strcmp(method, "ode4") != 0) return 0;
  if (compiled_work_.size() < 6 * static_cast<size_t>(diagram_.num_continuous_states())) return 0;
  current_block_ = -1;
  int stop = 0;
  // A spent function cannot cross: its check between steps would find nothing.
  if (crossings_spent_) after_step = nullptr;
  const long taken = compiled_->ode4(&frame_, t0, h, steps, x, compiled_work_.data(), after_step, context, &stop);
  *stopped = stop != 0;
  return taken;
}

void Simulator::Interpret(void* simulator, int k, double t, const double* x, double* xdot) {
  auto& sim = *static_cast<Simulator*>(simulator);
  sim.eval_time_ = t;  // inside a compiled solver loop, CalcRhs has not said
  const RhsCall& call = sim.rhs_all_[k];
  sim.current_block_ = sim.rhs_blocks_[call.view];
  sim.RunRhsCall(call, t, x, xdot);
  sim.current_block_ = -1;
}

void Simulator::BuildCalls() {
  Context& c = *context_;
  auto call = [&](int b, int port) {
    const BlockLayout& l = diagram_.layout(b);
    double* y = port >= 0 ? c.mutable_output({b, port}) : nullptr;
    return Call{&diagram_.block(b), port, b, l.eval_class, l.rate, l.x_offset, y, c.ViewOf(b), l.group};
  };
  for (const PortRef& p : diagram_.sorted_outputs()) major_calls_.push_back(call(p.block, p.port));
  // A triggered group's calls, in sorted order: its blocks lie in no group
  // inside it (the builder refuses one), so their own group is it.
  const std::vector<BlockGroup>& groups = diagram_.groups();
  triggered_calls_.resize(groups.size());
  std::vector<char> seen(diagram_.num_blocks(), 0);
  for (const Call& k : major_calls_) {
    if (k.group < 0 || groups[k.group].kind != BlockGroup::Kind::kTriggered) continue;
    triggered_calls_[k.group].push_back({k, !seen[k.block_index] && k.block->num_modes() > 0});
    seen[k.block_index] = 1;
  }
  group_active_.assign(groups.size(), 0);
  group_trigger_count_.assign(groups.size(), 0.0);
  entering_.reserve(groups.size());

  std::vector<int> view_of(diagram_.num_blocks(), -1);
  for (const ScheduledCall& k : RhsSchedule(diagram_)) {
    const int b = k.block;
    if (view_of[b] < 0) {
      view_of[b] = static_cast<int>(rhs_views_.size());
      rhs_views_.push_back(c.ViewOf(b));
      rhs_x_offsets_.push_back(diagram_.layout(b).x_offset);
      rhs_blocks_.push_back(b);
    }
    double* y = k.port >= 0 ? c.mutable_output({b, k.port}) : nullptr;
    rhs_all_.push_back({&diagram_.block(b), k.port, view_of[b], y});
  }
  // The units: a block's calls that follow one another (its outputs, then
  // its derivatives), batched where the block has a batched form of them;
  // else each call its own unit.
  std::vector<int> ports;
  for (size_t i = 0; i < rhs_all_.size();) {
    const RhsCall& call = rhs_all_[i];
    size_t j = i;
    ports.clear();
    for (; j < rhs_all_.size() && rhs_all_[j].view == call.view && rhs_all_[j].port >= 0; ++j)
      ports.push_back(rhs_all_[j].port);
    const bool derivatives = j < rhs_all_.size() && rhs_all_[j].view == call.view && rhs_all_[j].port == -1;
    if (derivatives) ++j;
    const Block& block = *call.block;
    const BlockContext& view = rhs_views_[call.view];
    const RhsBatch batch = options_.batched_calls
                               ? block.RhsBatchFor(view, ports.data(), static_cast<int>(ports.size()), derivatives)
                               : RhsBatch{};
    if (!batch.fn) {
      for (; i < j; ++i) rhs_units_.push_back({static_cast<int>(i), 1, nullptr, {}});
      continue;
    }
    const int b = rhs_blocks_[call.view];
    const RhsItem item{block.num_inputs() > 0 ? view.input(0) : nullptr,
                       view.inputs(),
                       view.parameters(),
                       block.num_outputs() > 0 ? c.mutable_output({b, 0}) : nullptr,
                       batch.k,
                       diagram_.layout(b).x_offset,
                       batch.a,
                       batch.b};
    rhs_units_.push_back({static_cast<int>(i), static_cast<int>(j - i), batch.fn, item});
    i = j;
  }
  rhs_program_.reserve(rhs_all_.size());
  rhs_items_.reserve(rhs_units_.size());
  rhs_calls_.reserve(rhs_all_.size());
  RebuildRhsCalls();
}

void Simulator::RebuildRhsCalls() {
  // clear() keeps the capacities: no allocation.
  rhs_program_.clear();
  rhs_items_.clear();
  rhs_calls_.clear();
  // Appends to the last op when it is of the same kind.
  auto append = [this](RhsBatchFn fn, int index) {
    if (!rhs_program_.empty() && rhs_program_.back().fn == fn) {
      ++rhs_program_.back().count;
    } else {
      rhs_program_.push_back({fn, index, 1});
    }
  };
  for (const RhsUnit& u : rhs_units_) {
    const bool gated = Gated(rhs_blocks_[rhs_all_[u.first].view]);
    if (!gated && u.fn) {
      rhs_items_.push_back(u.item);
      append(u.fn, static_cast<int>(rhs_items_.size()) - 1);
      continue;
    }
    for (int k = u.first; k < u.first + u.count; ++k) {
      RhsCall call = rhs_all_[k];
      if (gated && call.port != -1) continue;
      if (gated) call.port = -2;
      rhs_calls_.push_back(call);
      append(nullptr, static_cast<int>(rhs_calls_.size()) - 1);
    }
  }
}

bool Simulator::InGroup(int block, int group) const {
  for (int g = diagram_.layout(block).group; g >= 0; g = diagram_.groups()[g].parent)
    if (g == group) return true;
  return false;
}

int Simulator::size() const { return diagram_.num_continuous_states(); }

void Simulator::SetLog(std::vector<PortRef> signals, LogSink* sink) {
  log_signals_ = std::move(signals);
  sink_ = sink;
  int n = 0;
  for (const PortRef& p : log_signals_) n += diagram_.block(p.block).output(p.port).width;
  log_row_.assign(n, 0.0);
}

std::vector<std::string> Simulator::LogColumns() const {
  std::vector<std::string> columns;
  for (const PortRef& p : log_signals_) {
    const Block& b = diagram_.block(p.block);
    const OutputPortDecl& out = b.output(p.port);
    for (int i = 0; i < out.width; ++i)
      columns.push_back(b.name() + "." + out.name + "[" + std::to_string(i) + "]");
  }
  return columns;
}

void Simulator::Fail(double t, int block, const std::string& message) {
  std::string name = block >= 0 ? diagram_.block(block).name() : std::string();
  SimulationError error(t, name, message);
  finished_ = true;
  if (sink_) sink_->Finish(error.what());
  throw error;
}

void Simulator::Initialize() {
  Context& c = *context_;
  c.ResetState();
  PrepareCompiled();  // with the run's parameters and run constants
  if (compiled_ && compiled_work_.empty()) compiled_work_.assign(6 * static_cast<size_t>(diagram_.num_continuous_states()), 0.0);
  t_major_ = 0.0;
  major_steps_ = 0;
  next_log_ = 0;
  std::fill(next_hit_.begin(), next_hit_.end(), 0);
  for (MajorStepUpdate& u : updates_) u.next = 0;
  finished_ = false;
  solver_started_ = false;
  // A run starts afresh: the solver estimates its first step rather than
  // keep the one a previous run (of this simulator, or of a batch worker's)
  // had planned, so that a run's result does not depend on which runs came
  // before it (docs/semantics.md#restarts).
  if (solver_) solver_->ForgetStepSize();
  // Conditional subsystems start disabled, with zero outputs (an enabled
  // one's outputs are its gates', which hold their initial output); the
  // modes at t = 0 enable those whose enable input is > 0.
  if (!diagram_.groups().empty()) {
    std::fill(group_active_.begin(), group_active_.end(), 0);
    std::fill(group_trigger_count_.begin(), group_trigger_count_.end(), 0.0);
    RebuildRhsCalls();
    for (const BlockGroup& g : diagram_.groups())
      for (int b : g.members)
        for (int p = 0; p < diagram_.block(b).num_outputs(); ++p)
          std::fill_n(c.mutable_output({b, p}), diagram_.block(b).output(p).width, 0.0);
  }
  if (sink_) sink_->Begin(LogColumns());
  initialized_ = true;
  try {
    ComputeOutputs(0.0, Pass::kInitial);
    InitializeModes();
  } catch (const std::exception& e) {
    Fail(0.0, current_block_, e.what());
  }
}

void Simulator::ComputeOutputs(double t, Pass pass, const double* x) {
  if (!x) x = context_->continuous_state().data();
  eval_time_ = t;
  std::vector<Call>& calls =
      pass == Pass::kEvent ? continuous_calls_ : pass == Pass::kCrossings ? crossing_calls_ : major_calls_;
  for (Call& call : calls) {
    if (pass == Pass::kMajor) {
      if (call.eval_class == EvalClass::kConstant) continue;
      if (call.eval_class == EvalClass::kDiscrete && !rate_hit_[call.rate]) continue;
    }
    // A gated block is not computed, but a constant one is once, at t = 0.
    if (call.group >= 0 && !group_active_[call.group] && call.eval_class != EvalClass::kConstant) continue;
    current_block_ = call.block_index;
    call.view.Rebind(t, x + call.x_offset);
    call.block->CalcOutput(call.view, call.port, call.y);
  }
  current_block_ = -1;
}

namespace {
// One pass without branches: 0 * v is NaN exactly when v is not finite.
// Four sums, so that the additions do not wait on each other (the
// compiler pairs them into vector operations).
bool AllFinite(const double* v, int n) {
  double probe[4] = {0.0, 0.0, 0.0, 0.0};
  int i = 0;
  for (; i + 4 <= n; i += 4)
    for (int j = 0; j < 4; ++j) probe[j] += 0.0 * v[i + j];
  for (; i < n; ++i) probe[0] += 0.0 * v[i];
  const double all = (probe[0] + probe[1]) + (probe[2] + probe[3]);
  return all == all;
}
}  // namespace

void Simulator::CheckFinite(double t, bool outputs) {
  const Context& c = *context_;
  // Every output and state finite (the usual case) in one pass; else find
  // the first one of the sorted outputs, then of the states, that is not.
  if ((!outputs || AllFinite(c.output_buffer(), diagram_.output_buffer_size())) &&
      AllFinite(c.continuous_state().data(), diagram_.num_continuous_states()))
    return;
  if (outputs) {
    for (const PortRef& p : diagram_.sorted_outputs()) {
      const double* y = c.output(p);
      const OutputPortDecl& out = diagram_.block(p.block).output(p.port);
      for (int i = 0; i < out.width; ++i) {
        if (!std::isfinite(y[i])) {
          Fail(t, p.block, "output '" + out.name + "[" + std::to_string(i) + "]' is " +
                               (std::isnan(y[i]) ? "NaN" : "infinite"));
        }
      }
    }
  }
  const std::vector<double>& x = c.continuous_state();
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      int b = diagram_.BlockOfContinuousState(static_cast<int>(i));
      Fail(t, b, "continuous state " +
                     std::to_string(i - diagram_.layout(b).x_offset) + " is not finite");
    }
  }
}

namespace {
constexpr size_t kPrefetchAhead = 8;  // calls
}  // namespace

void Simulator::CalcRhs(double t, const double* x, double* xdot) {
  eval_time_ = t;
  current_block_ = -1;
  // Which call is running, for blaming a block if one throws (a batched
  // function does not).
  size_t k = 0;
  if (compiled_) {
    compiled_->rhs(&frame_, t, x, xdot);  // Interpret() blames the block that throws
  } else try {
    const size_t calls = rhs_calls_.size();
    for (const RhsOp& op : rhs_program_) {
      if (op.fn) {
        op.fn(rhs_items_.data() + op.first, op.count, t, x, xdot);
        continue;
      }
      for (k = op.first; k < static_cast<size_t>(op.first + op.count); ++k) {
        // Blocks live wherever the heap put them: in a large diagram,
        // loading each block's vtable pointer is a cache miss unless asked
        // for ahead.
        __builtin_prefetch(rhs_calls_[std::min(k + kPrefetchAhead, calls - 1)].block);
        RunRhsCall(rhs_calls_[k], t, x, xdot);
      }
    }
  } catch (...) {
    current_block_ = rhs_blocks_[rhs_calls_[k].view];
    throw;
  }
  current_block_ = -1;
  const int n = diagram_.num_continuous_states();
  if (AllFinite(xdot, n)) return;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(xdot[i])) {
      current_block_ = diagram_.BlockOfContinuousState(i);
      throw RecoverableRhsError("the derivative of state " +
                                std::to_string(i - diagram_.layout(current_block_).x_offset) +
                                " is not finite");
    }
  }
}

bool Simulator::HeldOutputsChanged() {
  const double* out = context_->output_buffer();
  bool changed = false;
  double* snap = held_snapshot_.data();
  for (const auto& [offset, width] : held_ranges_) {
    for (int i = 0; i < width; ++i, ++snap) {
      const double v = out[offset + i];
      // Bitwise comparison: any change, however small, restarts.
      if (std::memcmp(&v, snap, sizeof v) != 0) {
        changed = true;
        *snap = v;
      }
    }
  }
  return changed;
}

double Simulator::NextMajorTime() const {
  double next = options_.t_end;
  const std::vector<SampleTime>& rates = diagram_.rates();
  for (size_t r = 0; r < rates.size(); ++r) next = std::min(next, rates[r].HitTime(next_hit_[r]));
  if (options_.log_dt > 0.0)
    next = std::min(next, static_cast<double>(next_log_) * options_.log_dt);
  for (const MajorStepUpdate& u : updates_)
    if (u.period > 0.0) next = std::min(next, static_cast<double>(u.next) * u.period);
  return next;
}

bool Simulator::StepOnce() {
  if (!initialized_) Initialize();
  if (finished_) return false;
  Context& c = *context_;
  const double t = t_major_;
  c.set_time(t);
  const std::vector<SampleTime>& rates = diagram_.rates();
  for (size_t r = 0; r < rates.size(); ++r)
    rate_hit_[r] = SameHit(rates[r].HitTime(next_hit_[r]), t);
  const bool last = t >= options_.t_end || SameHit(t, options_.t_end);
  // The row at t_end is written even when log_dt does not divide t_end.
  const bool on_log_grid = SameHit(static_cast<double>(next_log_) * options_.log_dt, t);
  const bool log_now = options_.log_dt == 0.0 || on_log_grid || last;
  eval_time_ = t;
  try {
    // 1. Outputs in sorted order; the crossings that the step's new held
    // values (or an interval whose crossings are not located) make.
    ComputeOutputs(t, Pass::kMajor);
    bool modes_changed = false;
    if (!g_ref_.empty()) {
      EvaluateZeroCrossings(t, c.continuous_state().data(), g_now_.data());
      if (Compare(g_ref_.data(), g_now_.data(), /* located_too = */ true))
        modes_changed = Settle(t, Pass::kMajor);
      else
        std::copy(g_now_.begin(), g_now_.end(), g_ref_.begin());
    }
    CheckFinite(t);

    // 2. Log.
    if (log_now && sink_) {
      double* row = log_row_.data();
      for (const PortRef& p : log_signals_) {
        const int w = diagram_.block(p.block).output(p.port).width;
        const double* y = c.output(p);
        for (int i = 0; i < w; ++i) *row++ = y[i];
      }
      sink_->Record(t, log_row_.data(), static_cast<int>(log_row_.size()));
    }
    // A request to stop (Ctrl-C) is honoured here: the row of t is whole.
    if (const int signal = InterruptSignal(); signal != 0 && !last) {
      Interrupted stop(t, signal);
      finished_ = true;
      if (sink_) sink_->Finish(stop.what());
      throw stop;
    }

    // 3. Discrete updates of the blocks with a hit.
    for (int b : diagram_.discrete_blocks()) {
      const BlockLayout& l = diagram_.layout(b);
      if (Gated(b) || !rate_hit_[l.rate]) continue;
      current_block_ = b;
      double* next = xd_scratch_.data();
      diagram_.block(b).CalcDiscreteUpdate(c.ViewOf(b), next, c.abstract_state(b));
      std::copy(next, next + l.xd_size, c.discrete_state().data() + l.xd_offset);
    }
    // 3b. Major-step updates (a delay records its input), from the same
    // outputs: every major step, or the block's own times k * period.
    bool updates_restart = false;
    for (MajorStepUpdate& u : updates_) {
      const bool hit = u.period == 0.0 || SameHit(static_cast<double>(u.next) * u.period, t);
      if (!hit) continue;
      if (u.period > 0.0) ++u.next;
      if (Gated(u.block)) continue;  // a disabled subsystem's block records nothing
      current_block_ = u.block;
      const Block& block = diagram_.block(u.block);
      block.CalcMajorStepUpdate(c.ViewOf(u.block), c.abstract_state(u.block));
      updates_restart = updates_restart || block.major_step_update_restarts_solver();
    }
    current_block_ = -1;
    for (size_t r = 0; r < rates.size(); ++r)
      if (rate_hit_[r]) ++next_hit_[r];
    if (on_log_grid) ++next_log_;
    ++major_steps_;

    if (last) {
      finished_ = true;
      if (sink_) sink_->Finish("");
      return false;
    }

    // 4. Integrate the continuous states to the next major step.
    const double t_next = NextMajorTime();
    if (solver_) {
      double* x = c.continuous_state().data();
      const bool changed = HeldOutputsChanged() || modes_changed || updates_restart;
      if (!solver_started_ || changed ||
          options_.solver.restart == SolverConfig::Restart::kAlways) {
        solver_->Reset(t, x);
        solver_started_ = true;
      }
      if (compiled_) {
        crossings_spent_ = true;
        for (const ZcBlock& z : zc_blocks_)
          if (z.located && !diagram_.block(z.block).ZeroCrossingsSpent(c.ViewOf(z.block, t, x))) crossings_spent_ = false;
      }
      Integrate(t_next, x);
      // The states; the outputs in the buffer are the solver's last
      // evaluation's, at some stage's state (a compiled schedule keeps some
      // in registers): the next major step computes them at t_next and
      // checks them.
      CheckFinite(t_next, /* outputs = */ false);
    }
    t_major_ = t_next;
  } catch (const SimulationError&) {
    throw;
  } catch (const Interrupted&) {
    throw;
  } catch (const WriteError&) {
    // The log cannot be written: not the diagram's failure, and the sink
    // cannot take a last line.
    finished_ = true;
    throw;
  } catch (const SolverError& e) {
    int block = current_block_;
    if (block < 0 && e.state_index() >= 0)
      block = diagram_.BlockOfContinuousState(e.state_index());
    Fail(e.time(), block, e.what());
  } catch (const std::exception& e) {
    Fail(eval_time_, current_block_, e.what());
  }
  return true;
}

void Simulator::Run() {
  const InterruptibleScope interruptible;  // Ctrl-C ends the run at a major step
  Initialize();
  while (StepOnce()) {
  }
}

SolverStats Simulator::solver_stats() const {
  SolverStats s = solver_ ? solver_->stats() : SolverStats{};
  s.zero_crossings = events_handled_;
  return s;
}

// ---------------------------------------------------------------------------
// Zero crossings.

void Simulator::BuildZeroCrossings() {
  const bool all_off = options_.solver.zero_crossing == SolverConfig::ZeroCrossing::kOff;
  std::vector<char> seen(diagram_.num_blocks(), 0);
  int offset = 0;
  for (const Call& call : major_calls_) {
    if (call.eval_class == EvalClass::kContinuous) continuous_calls_.push_back(call);
    const int b = call.block_index;
    const Block& block = *call.block;
    if (seen[b] || block.num_zero_crossings() == 0) continue;
    seen[b] = 1;
    const int n = block.num_zero_crossings();
    const bool located = !all_off && block.zero_crossing_located() &&
                         call.eval_class == EvalClass::kContinuous;
    zc_blocks_.push_back({b, offset, n, located});
    for (int i = 0; i < n; ++i) {
      zc_of_g_.push_back(static_cast<int>(zc_blocks_.size()) - 1);
      g_directions_.push_back(block.zero_crossing_directions()[i]);
      if (located) {
        located_.push_back(offset + i);
        located_directions_.push_back(block.zero_crossing_directions()[i]);
        located_block_.push_back(b);
      }
    }
    offset += n;
  }
  // Blocks without outputs (none declare crossings today) would be missed:
  // every block with functions has at least one output port.
  BuildCrossingCalls();
  g_ref_.assign(offset, 0.0);
  g_now_.assign(offset, 0.0);
  g_solver_.assign(offset, 0.0);
  crossed_.assign(offset, 0);
  crossed_at_t_.assign(offset, 0);
  handled_.assign(zc_blocks_.size(), 0);
}

void Simulator::BuildCrossingCalls() {
  // The continuous outputs that drive a located function's block, and
  // those that drive them through direct feedthrough, walked back from the
  // blocks' inputs. The others are not needed to evaluate the functions.
  std::vector<char> needed(diagram_.output_buffer_size(), 0);  // by output offset
  std::vector<std::pair<int, int>> inputs;                     // (block, input port) to follow
  for (const ZcBlock& z : zc_blocks_)
    if (z.located)
      for (int i = 0; i < diagram_.block(z.block).num_inputs(); ++i) inputs.push_back({z.block, i});
  while (!inputs.empty()) {
    const auto [b, i] = inputs.back();
    inputs.pop_back();
    const PortRef src = diagram_.Driver(b, i);
    if (src.block < 0 || diagram_.layout(src.block).eval_class != EvalClass::kContinuous) continue;
    char& mark = needed[diagram_.OutputOffset(src)];
    if (mark) continue;
    mark = 1;
    for (int in : diagram_.block(src.block).output(src.port).feedthrough) inputs.push_back({src.block, in});
  }
  for (const Call& call : continuous_calls_)
    if (needed[diagram_.OutputOffset({call.block_index, call.port})]) crossing_calls_.push_back(call);
}

void Simulator::EvaluateZeroCrossings(double t, const double* x, double* g) {
  Context& c = *context_;
  for (const ZcBlock& z : zc_blocks_) {
    current_block_ = z.block;
    BlockContext view = c.ViewOf(z.block, t, x);
    diagram_.block(z.block).CalcZeroCrossings(view, g + z.g_offset);
  }
  current_block_ = -1;
}

void Simulator::CalcZeroCrossings(double t, const double* x, double* g) {
  // The solver's x is not the context's: the continuous outputs that the
  // functions read are computed from it first, as in an evaluation of the
  // right-hand side.
  ComputeOutputs(t, Pass::kCrossings, x);
  EvaluateZeroCrossings(t, x, g_solver_.data());
  // A gated block's functions do not cross: the solver restarts when its
  // group runs again.
  for (size_t i = 0; i < located_.size(); ++i) g[i] = Gated(located_block_[i]) ? 1.0 : g_solver_[located_[i]];
}

void Simulator::InitializeModes() {
  if (zc_blocks_.empty()) return;
  Context& c = *context_;
  double* x = c.continuous_state().data();
  // Each block sets its modes from its inputs, which the modes of the
  // blocks before it set (a step at t = 0 into a saturation: the step's
  // mode makes its output final, which puts the saturation at its limit).
  // So the modes are set and the outputs computed again until no mode
  // changes; each pass settles at least one more block of the chain, so
  // there are at most as many passes as blocks with modes, and one more.
  std::vector<double> before;  // at initialization only, not on the hot path
  for (size_t pass = 0;; ++pass) {
    before = c.modes();
    for (const ZcBlock& z : zc_blocks_) {
      if (Gated(z.block)) continue;
      current_block_ = z.block;
      const Block& block = diagram_.block(z.block);
      block.UpdateModes(c.ViewOf(z.block), nullptr, c.modes().data() + c.mode_offset(z.block),
                        x + diagram_.layout(z.block).x_offset);
    }
    current_block_ = -1;
    ApplyGroupChanges(0.0, Pass::kInitial);
    // What the modes (an external initial condition) change.
    ComputeOutputs(0.0, Pass::kInitial);
    if (c.modes() == before) break;
    if (pass > zc_blocks_.size())
      Fail(0.0, -1, "the blocks' modes at t = 0 do not settle: each setting of them changes another");
  }
  EvaluateZeroCrossings(0.0, x, g_ref_.data());
  consecutive_ = 0;
  last_event_time_ = 0.0;
}

bool Simulator::Compare(const double* before, const double* after, bool located_too) {
  bool any = false;
  for (size_t i = 0; i < crossed_.size(); ++i) {
    const ZcBlock& z = zc_blocks_[zc_of_g_[i]];
    crossed_[i] = 0;
    if ((z.located && !located_too) || handled_[zc_of_g_[i]] || Gated(z.block)) continue;
    // A function that starts at zero (it was just crossed) has not crossed
    // again until it changes sign.
    if (before[i] == 0.0) continue;
    crossed_[i] = CrossingDirection(before[i], after[i], g_directions_[i]);
    any = any || crossed_[i] != 0;
  }
  return any;
}

bool Simulator::Settle(double t, Pass pass) {
  Context& c = *context_;
  double* x = c.continuous_state().data();
  const double tolerance = 1e-12 * std::max(1.0, std::fabs(t));
  const long limit = options_.solver.max_consecutive_crossings;
  bool changed = false;
  std::fill(handled_.begin(), handled_.end(), 0);
  std::fill(crossed_at_t_.begin(), crossed_at_t_.end(), 0);
  while (true) {
    int last_block = -1;
    for (size_t i = 0; i < crossed_.size(); ++i)
      if (crossed_[i] != 0) crossed_at_t_[i] = crossed_[i];
    for (size_t k = 0; k < zc_blocks_.size(); ++k) {
      const ZcBlock& z = zc_blocks_[k];
      const int* crossed = crossed_.data() + z.g_offset;
      if (std::all_of(crossed, crossed + z.g_size, [](int d) { return d == 0; })) continue;
      handled_[k] = 1;
      last_block = z.block;
      current_block_ = z.block;
      const Block& block = diagram_.block(z.block);
      block.UpdateModes(c.ViewOf(z.block, t, x), crossed, c.modes().data() + c.mode_offset(z.block),
                        x + diagram_.layout(z.block).x_offset);
      ++events_handled_;
      if (events_)
        for (int i = 0; i < z.g_size; ++i)
          if (crossed[i] != 0) events_->Event(t, block.name(), i, crossed[i]);
    }
    current_block_ = -1;
    if (last_block < 0) break;
    changed = true;
    ApplyGroupChanges(t, pass);
    consecutive_ = std::fabs(t - last_event_time_) <= tolerance ? consecutive_ + 1 : 1;
    last_event_time_ = t;
    if (consecutive_ > limit)
      Fail(t, last_block,
           "more than max_consecutive_crossings = " + std::to_string(limit) +
               " zero crossings in a row at one time (the signal chatters, or the model is Zeno: "
               "its events come ever closer); solver option max_consecutive_crossings raises the limit, "
               "zero_crossing: false on the block stops locating them");
    // What the new modes change, and the crossings that makes.
    std::copy(g_now_.begin(), g_now_.end(), g_ref_.begin());
    ComputeOutputs(t, pass);
    EvaluateZeroCrossings(t, x, g_now_.data());
    Compare(g_ref_.data(), g_now_.data(), /* located_too = */ true);
    std::fill(handled_.begin(), handled_.end(), 0);
  }
  // The reference for the next interval: where the functions are now; a
  // function just crossed that rounding left on its old side counts as zero.
  std::copy(g_now_.begin(), g_now_.end(), g_ref_.begin());
  for (size_t i = 0; i < g_ref_.size(); ++i)
    if ((crossed_at_t_[i] > 0 && g_ref_[i] < 0.0) || (crossed_at_t_[i] < 0 && g_ref_[i] > 0.0)) g_ref_[i] = 0.0;
  return changed;
}

bool Simulator::ApplyGroupChanges(double t, Pass pass) {
  const std::vector<BlockGroup>& groups = diagram_.groups();
  if (groups.empty()) return false;
  Context& c = *context_;
  bool changed = false;
  for (size_t g = 0; g < groups.size(); ++g) {
    const BlockGroup& group = groups[g];
    const bool parent_runs = group.parent < 0 || group_active_[group.parent];
    const double mode = c.modes()[c.mode_offset(group.control_block)];
    if (group.kind == BlockGroup::Kind::kTriggered) {
      if (mode == group_trigger_count_[g]) continue;
      group_trigger_count_[g] = mode;
      if (parent_runs) RunTriggered(static_cast<int>(g), t);
      changed = true;
      continue;
    }
    const bool runs = parent_runs && mode > 0.0;
    if (runs == static_cast<bool>(group_active_[g])) continue;
    group_active_[g] = runs;
    changed = true;
    if (runs) entering_.push_back(static_cast<int>(g));
  }
  if (!changed) return false;
  RebuildRhsCalls();
  if (entering_.empty()) return true;
  // The groups enabled again: their states reset when asked, then their
  // blocks' modes set from their signals, as at t = 0, and their functions'
  // values taken afresh (what they did while disabled is no crossing).
  double* x = c.continuous_state().data();
  for (int g : entering_) {
    if (!groups[g].reset_states) continue;
    for (int b : groups[g].members) {
      const BlockLayout& l = diagram_.layout(b);
      current_block_ = b;
      diagram_.block(b).SetInitialState(c.ViewOf(b), x + l.x_offset,
                                        c.discrete_state().data() + l.xd_offset, c.abstract_state(b));
    }
  }
  ComputeOutputs(t, pass);
  auto entering = [&](int b) {
    return std::any_of(entering_.begin(), entering_.end(), [&](int g) { return InGroup(b, g); });
  };
  for (const ZcBlock& z : zc_blocks_) {
    if (!entering(z.block)) continue;
    current_block_ = z.block;
    diagram_.block(z.block).UpdateModes(c.ViewOf(z.block, t, x), nullptr,
                                        c.modes().data() + c.mode_offset(z.block),
                                        x + diagram_.layout(z.block).x_offset);
  }
  ComputeOutputs(t, pass);
  for (const ZcBlock& z : zc_blocks_) {
    if (!entering(z.block)) continue;
    current_block_ = z.block;
    diagram_.block(z.block).CalcZeroCrossings(c.ViewOf(z.block, t, x), g_now_.data() + z.g_offset);
  }
  current_block_ = -1;
  entering_.clear();
  return true;
}

void Simulator::RunTriggered(int group, double t) {
  Context& c = *context_;
  double* x = c.continuous_state().data();
  // Outputs in sorted order, each block's modes set from its inputs first
  // (the block runs once, at this instant), then the discrete updates.
  for (TriggeredCall& k : triggered_calls_[group]) {
    Call& call = k.call;
    current_block_ = call.block_index;
    call.view.Rebind(t, x + call.x_offset);
    if (k.set_modes)
      call.block->UpdateModes(call.view, nullptr, c.modes().data() + c.mode_offset(call.block_index), nullptr);
    call.block->CalcOutput(call.view, call.port, call.y);
  }
  for (int b : diagram_.groups()[group].members) {
    const BlockLayout& l = diagram_.layout(b);
    if (l.xd_size == 0) continue;
    current_block_ = b;
    double* next = xd_scratch_.data();
    diagram_.block(b).CalcDiscreteUpdate(c.ViewOf(b, t, x), next, c.abstract_state(b));
    std::copy(next, next + l.xd_size, c.discrete_state().data() + l.xd_offset);
  }
  current_block_ = -1;
}

Advance Simulator::Integrate(double t_next, double* x) {
  Advance a = solver_->AdvanceTo(t_next, x);
  while (a.crossing && !g_ref_.empty()) {
    const double te = a.t;
    context_->set_time(te);
    ComputeOutputs(te, Pass::kEvent);
    EvaluateZeroCrossings(te, x, g_now_.data());
    // The located crossings, as the solver found them; the others by sign.
    Compare(g_ref_.data(), g_now_.data(), /* located_too = */ false);
    const int* found = solver_->crossings();
    for (size_t i = 0; i < located_.size(); ++i) crossed_[located_[i]] = found[i];
    Settle(te, Pass::kEvent);
    CheckFinite(te);
    solver_->ForgetStepSize();
    solver_->Reset(te, x);
    if (te >= t_next) break;
    a = solver_->AdvanceTo(t_next, x);
  }
  return a;
}

}  // namespace blockflow
