#include "blockflow/engine/diagram_builder.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "blockflow/engine/context.h"
#include "blockflow/engine/signal_ref.h"

namespace blockflow {

namespace {

// A connection's end, "block.port", read by ParseSignalRef (docs/format.md,
// Connections): split at its last '.'; a wire joins whole ports, so an
// index is no end of one.
std::optional<SignalRef> WireEnd(const std::string& text) {
  std::optional<SignalRef> ref = ParseSignalRef(text);
  if (ref && ref->index >= 0) return std::nullopt;
  return ref;
}

std::vector<std::string> PortNames(const Block& b, bool inputs) {
  std::vector<std::string> names;
  int n = inputs ? b.num_inputs() : b.num_outputs();
  for (int i = 0; i < n; ++i)
    names.push_back(inputs ? b.input(i).name : b.output(i).name);
  return names;
}

// The resolved timing of a block while sample times propagate: a lattice
// kUnknown < kConstant < kDiscrete(rate) < kHeld < kContinuous.
struct Timing {
  enum Level { kUnknown, kConstant, kDiscrete, kHeld, kContinuous } level = kUnknown;
  int rate = -1;
  friend bool operator==(const Timing& a, const Timing& b) {
    return a.level == b.level && a.rate == b.rate;
  }
};

Timing Join(Timing a, Timing b) {
  if (a.level == Timing::kUnknown) return b;
  if (b.level == Timing::kUnknown) return a;
  if (a.level == Timing::kDiscrete && b.level == Timing::kDiscrete)
    return a.rate == b.rate ? a : Timing{Timing::kHeld, -1};
  return a.level >= b.level ? a : b;
}

bool SameRate(const SampleTime& a, const SampleTime& b) {
  return SameHit(a.period, b.period) && SameHit(a.offset, b.offset);
}

// The strongly connected components of a graph given by the successors of
// each node (Tarjan's algorithm, iterative), and in `component` the
// component of each node.
std::vector<std::vector<int>> StronglyConnectedComponents(const std::vector<std::vector<int>>& succ,
                                                          std::vector<int>* component) {
  const int n = static_cast<int>(succ.size());
  std::vector<int> idx(n, -1), low(n, 0);
  std::vector<int>& comp = *component;
  comp.assign(n, -1);
  std::vector<bool> on_stack(n, false);
  std::vector<int> stack;
  std::vector<std::vector<int>> components;
  int counter = 0;
  for (int root = 0; root < n; ++root) {
    if (idx[root] >= 0) continue;
    std::vector<std::pair<int, size_t>> call{{root, 0}};
    idx[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!call.empty()) {
      auto& [v, next] = call.back();
      if (next < succ[v].size()) {
        int w = succ[v][next++];
        if (idx[w] < 0) {
          idx[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = true;
          call.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], idx[w]);
        }
        continue;
      }
      if (low[v] == idx[v]) {
        std::vector<int> c;
        int w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          comp[w] = static_cast<int>(components.size());
          c.push_back(w);
        } while (w != v);
        components.push_back(std::move(c));
      }
      int finished = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[finished]);
    }
  }
  return components;
}

// A shortest cycle (breadth first) through component `ci`, whose nodes are
// `members`, from its lowest node back to it: the nodes in the order
// signals flow, starting there.
std::vector<int> CycleThrough(const std::vector<std::vector<int>>& succ, const std::vector<int>& comp,
                              int ci, const std::vector<int>& members) {
  const int start = *std::min_element(members.begin(), members.end());
  std::vector<int> parent(succ.size(), -1);
  std::queue<int> q;
  q.push(start);
  int last = -1;
  while (!q.empty() && last < 0) {
    int v = q.front();
    q.pop();
    for (int w : succ[v]) {
      if (comp[w] != ci) continue;
      if (w == start) { last = v; break; }
      if (parent[w] < 0) { parent[w] = v; q.push(w); }
    }
  }
  std::vector<int> path;
  for (int v = last; v != start && v >= 0; v = parent[v]) path.push_back(v);
  path.push_back(start);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

void DiagramBuilder::Connect(std::string from_block, std::string from_port,
                             std::string to_block, std::string to_port,
                             SourceLoc loc) {
  wires_.push_back({std::move(from_block), std::move(from_port),
                    std::move(to_block), std::move(to_port), std::move(loc)});
}

void DiagramBuilder::Connect(const std::string& from, const std::string& to,
                             SourceLoc loc) {
  std::optional<SignalRef> out = WireEnd(from), in = WireEnd(to);
  if (!out || !in) {
    throw InputError(ErrorKind::kBadConnection, loc,
                     "a connection is 'block.port -> block.port', got '" +
                         from + " -> " + to + "'");
  }
  Connect(std::move(out->block), std::move(out->port), std::move(in->block), std::move(in->port),
          std::move(loc));
}

const Block* DiagramBuilder::FindBlock(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? nullptr : blocks_[it->second].block.get();
}

// What Build() works out, phase by phase. Ports are numbered across the
// diagram: input `i` of block `b` is input slot input_begin[b] + i, and its
// output `p` is output node output_begin[b] + p.
struct DiagramBuilder::Plan {
  int num_blocks = 0;
  // CheckUniqueNames: the first block of each name, and the names once each.
  std::unordered_map<std::string, int> index;
  std::vector<std::string> names;
  // NumberPorts.
  std::vector<int> input_begin, output_begin;
  int num_inputs = 0, num_outputs = 0, max_input_width = 1;
  std::vector<PortRef> nodes;  // the output port of each output node
  // ResolveDrivers: the output that drives each input slot and the wire
  // that says so, and the inputs that some wire names, even a wire refused
  // (an unknown source, a width mismatch): those are not also reported as
  // unconnected.
  std::vector<PortRef> drivers;
  std::vector<const SourceLoc*> driver_loc;
  std::vector<bool> wired;
  // The sample-time phases: the distinct discrete rates, and each block's.
  std::vector<SampleTime> rates;
  std::vector<Timing> timing;
  // CheckGroups: the conditional subsystems, resolved, and whether each
  // block runs at a trigger (it lies in a triggered subsystem).
  std::vector<BlockGroup> groups;
  std::vector<char> triggered;
  // SortOutputs: the nodes each node feeds through direct feedthrough, and
  // the nodes in evaluation order (short of num_outputs when some lie on or
  // behind an algebraic loop).
  std::vector<std::vector<int>> succ;
  std::vector<PortRef> sorted;
};

std::unique_ptr<Diagram> DiagramBuilder::Build() {
  DiagnosticList errors;
  Plan plan;
  plan.num_blocks = num_blocks();
  CheckUniqueNames(plan, errors);
  NumberPorts(plan);
  ResolveDrivers(plan, errors);
  CheckInputsDriven(plan, errors);
  CheckGroups(plan, errors);
  CheckDeclaredSampleTimes(plan, errors);
  PropagateSampleTimes(plan);
  CheckResolvedSampleTimes(plan, errors);
  SortOutputs(plan);
  CheckNoAlgebraicLoops(plan, errors);
  errors.ThrowIfAny();

  std::unique_ptr<Diagram> d(new Diagram());
  LayOutStates(plan, *d);
  LayOutInputs(plan, *d);
  d->sorted_outputs_ = std::move(plan.sorted);
  d->groups_ = std::move(plan.groups);
  ScheduleDerivatives(plan, *d);
  for (Entry& e : blocks_) d->blocks_.push_back(std::move(e.block));
  index_.clear();
  d->index_ = std::move(plan.index);
  blocks_.clear();
  wires_.clear();
  groups_.clear();
  return d;
}

void DiagramBuilder::CheckUniqueNames(Plan& plan, DiagnosticList& errors) const {
  for (int b = 0; b < plan.num_blocks; ++b) {
    const Block& block = *blocks_[b].block;
    auto [it, fresh] = plan.index.emplace(block.name(), b);
    if (!fresh) {
      std::string first = blocks_[it->second].loc.ToString();
      errors.Add(ErrorKind::kDuplicateId, blocks_[b].loc,
                 "block id '" + block.name() + "' is used twice" +
                     (first.empty() ? "" : " (first at " + first + ")"));
    } else {
      plan.names.push_back(block.name());
    }
  }
}

void DiagramBuilder::NumberPorts(Plan& plan) const {
  const int nb = plan.num_blocks;
  plan.input_begin.resize(nb);
  plan.output_begin.resize(nb);
  for (int b = 0; b < nb; ++b) {
    const Block& block = *blocks_[b].block;
    plan.input_begin[b] = plan.num_inputs;
    plan.output_begin[b] = plan.num_outputs;
    plan.num_inputs += block.num_inputs();
    plan.num_outputs += block.num_outputs();
    for (int i = 0; i < block.num_inputs(); ++i)
      plan.max_input_width = std::max(plan.max_input_width, block.input(i).width);
  }
  plan.nodes.resize(plan.num_outputs);
  for (int b = 0; b < nb; ++b)
    for (int p = 0; p < blocks_[b].block->num_outputs(); ++p)
      plan.nodes[plan.output_begin[b] + p] = {b, p};
}

void DiagramBuilder::ResolveDrivers(Plan& plan, DiagnosticList& errors) const {
  plan.drivers.assign(plan.num_inputs, PortRef{});
  plan.driver_loc.assign(plan.num_inputs, nullptr);
  plan.wired.assign(plan.num_inputs, false);
  // What is said about an unknown name is worked out once per name: a YAML
  // alias can repeat one wrong connection thousands of times, and each
  // suggestion compares the name with every block or port.
  std::unordered_map<std::string, std::string> said;
  auto say = [&](const std::string& key, auto&& make) -> const std::string& {
    auto it = said.find(key);
    if (it == said.end()) it = said.emplace(key, make()).first;
    return it->second;
  };
  auto find_block = [&](const std::string& name, const SourceLoc& loc) -> int {
    auto it = plan.index.find(name);
    if (it != plan.index.end()) return it->second;
    errors.Add(ErrorKind::kUnknownBlock, loc,
               say("block " + name, [&] {
                 return "no block named '" + name + "'" + DidYouMean(name, plan.names);
               }));
    return -1;
  };
  auto no_port = [&](int block, bool input, const std::string& port) -> const std::string& {
    return say(std::to_string(block) + (input ? " input " : " output ") + port, [&] {
      const Block& b = *blocks_[block].block;
      return "block '" + b.name() + "' (" + b.type_name() + ") has no " +
             (input ? "input '" : "output '") + port + "'" + DidYouMean(port, PortNames(b, input)) +
             "; its " + (input ? "inputs" : "outputs") + " are: " + JoinNames(PortNames(b, input));
    });
  };
  for (const Wire& w : wires_) {
    int fb = find_block(w.from_block, w.loc);
    int tb = find_block(w.to_block, w.loc);
    int fp = -1, tp = -1;
    if (fb >= 0) {
      fp = blocks_[fb].block->FindOutput(w.from_port);
      if (fp < 0) errors.Add(ErrorKind::kUnknownPort, w.loc, no_port(fb, false, w.from_port));
    }
    if (tb >= 0) {
      tp = blocks_[tb].block->FindInput(w.to_port);
      if (tp < 0) errors.Add(ErrorKind::kUnknownPort, w.loc, no_port(tb, true, w.to_port));
      else plan.wired[plan.input_begin[tb] + tp] = true;
    }
    if (fp < 0 || tp < 0) continue;
    const int out_w = blocks_[fb].block->output(fp).width;
    const int in_w = blocks_[tb].block->input(tp).width;
    if (out_w != in_w) {
      errors.Add(ErrorKind::kWidthMismatch, w.loc,
                 w.from_block + "." + w.from_port + " has width " +
                     std::to_string(out_w) + " but " + w.to_block + "." +
                     w.to_port + " expects width " + std::to_string(in_w));
      continue;
    }
    const int slot = plan.input_begin[tb] + tp;
    if (plan.drivers[slot].block >= 0) {
      const Block& prev = *blocks_[plan.drivers[slot].block].block;
      std::string where = plan.driver_loc[slot] ? plan.driver_loc[slot]->ToString() : "";
      errors.Add(ErrorKind::kDrivenTwice, w.loc,
                 "input " + w.to_block + "." + w.to_port +
                     " is already driven by " + prev.name() + "." +
                     prev.output(plan.drivers[slot].port).name +
                     (where.empty() ? "" : " (at " + where + ")"));
      continue;
    }
    plan.drivers[slot] = {fb, fp};
    plan.driver_loc[slot] = &w.loc;
  }
}

void DiagramBuilder::CheckInputsDriven(const Plan& plan, DiagnosticList& errors) const {
  for (int b = 0; b < plan.num_blocks; ++b) {
    const Block& block = *blocks_[b].block;
    for (int i = 0; i < block.num_inputs(); ++i) {
      if (!plan.wired[plan.input_begin[b] + i] && !block.input(i).optional)
        errors.Add(ErrorKind::kNotDriven, blocks_[b].loc,
                   "input " + block.name() + "." + block.input(i).name +
                       " (width " + std::to_string(block.input(i).width) +
                       ") is not connected");
    }
  }
}

void DiagramBuilder::CheckGroups(Plan& plan, DiagnosticList& errors) const {
  const int ng = static_cast<int>(groups_.size());
  plan.triggered.assign(plan.num_blocks, 0);
  for (int g = 0; g < ng; ++g) {
    BlockGroup group = groups_[g].group;
    const SourceLoc& loc = groups_[g].loc;
    if (group.parent >= g || group.parent < -1)
      throw std::logic_error("DiagramBuilder: a group's parent must be added before it");
    auto it = plan.index.find(group.control);
    if (it == plan.index.end() || blocks_[it->second].block->num_modes() < 1)
      throw std::logic_error("DiagramBuilder: group control '" + group.control + "' is not a block with a mode");
    group.control_block = it->second;
    if (group.parent >= 0 && plan.groups[group.parent].kind == BlockGroup::Kind::kTriggered)
      errors.Add(ErrorKind::kBadValue, loc,
                 "a conditional subsystem cannot lie inside a triggered subsystem (its blocks run only at the "
                 "trigger); move it out, or make the outer one enabled");
    plan.groups.push_back(std::move(group));
  }
  // A block lies in its own group and in every group around it.
  for (int b = 0; b < plan.num_blocks; ++b) {
    for (int g = blocks_[b].group; g >= 0; g = plan.groups[g].parent) {
      plan.groups[g].members.push_back(b);
      if (plan.groups[g].kind == BlockGroup::Kind::kTriggered) plan.triggered[b] = 1;
    }
    if (!plan.triggered[b]) continue;
    const Block& block = *blocks_[b].block;
    if (block.num_continuous_states() > 0)
      errors.Add(ErrorKind::kSampleTime, blocks_[b].loc,
                 "block '" + block.name() + "' (" + block.type_name() +
                     ") has continuous states, but a triggered subsystem runs only at its triggers; "
                     "use an enabled subsystem, or a discrete block");
    else if (!block.sample_time().is_inherited() && !block.sample_time().is_constant())
      errors.Add(ErrorKind::kSampleTime, blocks_[b].loc,
                 "block '" + block.name() + "' lies in a triggered subsystem, whose blocks run at its "
                 "triggers: give it sample_time: inherited (or constant), or none (it has '" + block.sample_time().ToString() + "')");
  }
}

void DiagramBuilder::CheckDeclaredSampleTimes(Plan& plan, DiagnosticList& errors) const {
  auto rate_of = [&](const SampleTime& st) {
    for (size_t r = 0; r < plan.rates.size(); ++r)
      if (SameRate(plan.rates[r], st)) return static_cast<int>(r);
    plan.rates.push_back(st);
    return static_cast<int>(plan.rates.size()) - 1;
  };
  plan.timing.assign(plan.num_blocks, Timing{});
  for (int b = 0; b < plan.num_blocks; ++b) {
    const Block& block = *blocks_[b].block;
    const SampleTime& st = block.sample_time();
    // A triggered subsystem's blocks are computed at its triggers and held
    // in between (CheckGroups refused any other sample time).
    if (plan.triggered[b]) {
      plan.timing[b] = st.is_constant() ? Timing{Timing::kConstant, -1} : Timing{Timing::kHeld, -1};
      continue;
    }
    if (st.is_discrete()) {
      if (!(st.period > 0.0) || !std::isfinite(st.period)) {
        errors.Add(ErrorKind::kSampleTime, blocks_[b].loc,
                   "block '" + block.name() + "': a sample period must be > 0");
        continue;
      }
      if (!(st.offset >= 0.0 && st.offset < st.period)) {
        errors.Add(ErrorKind::kSampleTime, blocks_[b].loc,
                   "block '" + block.name() +
                       "': a sample offset must be in [0, period)");
        continue;
      }
      if (block.num_continuous_states() > 0) {
        errors.Add(ErrorKind::kSampleTime, blocks_[b].loc,
                   "block '" + block.name() +
                       "' has continuous states, so it cannot be discrete");
        continue;
      }
      plan.timing[b] = {Timing::kDiscrete, rate_of(st)};
    } else if (st.is_continuous() || block.num_continuous_states() > 0) {
      if (st.is_constant())
        errors.Add(ErrorKind::kSampleTime, blocks_[b].loc,
                   "block '" + block.name() +
                       "' has continuous states, so it cannot be constant");
      plan.timing[b] = {Timing::kContinuous, -1};
    } else if (st.is_constant()) {
      plan.timing[b] = {Timing::kConstant, -1};
    }
  }
}

void DiagramBuilder::PropagateSampleTimes(Plan& plan) const {
  const int nb = plan.num_blocks;
  std::vector<std::vector<int>> downstream(nb);
  for (int b = 0; b < nb; ++b) {
    for (int i = 0; i < blocks_[b].block->num_inputs(); ++i) {
      int src = plan.drivers[plan.input_begin[b] + i].block;
      if (src >= 0) downstream[src].push_back(b);
    }
  }
  std::vector<int> work;
  for (int b = 0; b < nb; ++b)
    if (plan.timing[b].level != Timing::kUnknown) work.push_back(b);
  while (!work.empty()) {
    int src = work.back();
    work.pop_back();
    for (int b : downstream[src]) {
      if (plan.triggered[b] || !blocks_[b].block->sample_time().is_inherited() ||
          blocks_[b].block->num_continuous_states() > 0)
        continue;
      Timing joined = Join(plan.timing[b], plan.timing[src]);
      if (!(joined == plan.timing[b])) {
        plan.timing[b] = joined;
        work.push_back(b);
      }
    }
  }
  for (Timing& t : plan.timing)
    if (t.level == Timing::kUnknown) t = {Timing::kConstant, -1};
}

void DiagramBuilder::CheckResolvedSampleTimes(const Plan& plan, DiagnosticList& errors) const {
  for (int b = 0; b < plan.num_blocks; ++b) {
    const Block& block = *blocks_[b].block;
    // A source whose output moves with time, computed once, would hold its
    // value at t = 0 for the whole run.
    if (block.time_varying() && plan.timing[b].level == Timing::kConstant)
      errors.Add(ErrorKind::kSampleTime, blocks_[b].loc,
                 "block '" + block.name() + "' (" + block.type_name() +
                     ") has an output that changes with time, but its sample time '" +
                     block.sample_time().ToString() +
                     "' makes it constant (nothing drives it to inherit a rate from); give it "
                     "'continuous' or a period");
    if (const SampleTime& want = block.input_sample_time(); want.is_discrete()) {
      for (int i = 0; i < block.num_inputs(); ++i) {
        const PortRef src = plan.drivers[plan.input_begin[b] + i];
        if (src.block < 0) continue;
        const Timing& got = plan.timing[src.block];
        // A constant is a signal of every rate.
        if (got.level == Timing::kConstant) continue;
        if (got.level == Timing::kDiscrete && SameRate(plan.rates[got.rate], want)) continue;
        const std::string runs = got.level == Timing::kDiscrete ? plan.rates[got.rate].ToString()
                                 : got.level == Timing::kHeld   ? "several discrete rates"
                                                                : "continuous";
        errors.Add(ErrorKind::kSampleTime, blocks_[b].loc,
                   "block '" + block.name() + "' (" + block.type_name() + ") expects input " +
                       block.input(i).name + " at " + want.ToString() + ", but its driver '" +
                       blocks_[src.block].block->name() + "' runs at " + runs);
      }
    }
    if (block.num_discrete_states() > 0 && plan.timing[b].level != Timing::kDiscrete && !plan.triggered[b]) {
      errors.Add(ErrorKind::kSampleTime, blocks_[b].loc,
                 "block '" + block.name() + "' (" + block.type_name() +
                     ") has discrete states and needs one discrete rate, but "
                     "its inputs give it none; give it a sample_time");
    }
  }
}

void DiagramBuilder::SortOutputs(Plan& plan) const {
  // Kahn's algorithm, ties broken by declaration order so that the order is
  // deterministic.
  plan.succ.assign(plan.num_outputs, {});
  std::vector<int> indegree(plan.num_outputs, 0);
  for (int b = 0; b < plan.num_blocks; ++b) {
    const Block& block = *blocks_[b].block;
    for (int p = 0; p < block.num_outputs(); ++p) {
      for (int in : block.output(p).feedthrough) {
        PortRef src = plan.drivers[plan.input_begin[b] + in];
        if (src.block < 0) continue;
        plan.succ[plan.output_begin[src.block] + src.port].push_back(plan.output_begin[b] + p);
        ++indegree[plan.output_begin[b] + p];
      }
    }
  }
  plan.sorted.reserve(plan.num_outputs);
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (int n = 0; n < plan.num_outputs; ++n)
    if (indegree[n] == 0) ready.push(n);
  while (!ready.empty()) {
    int n = ready.top();
    ready.pop();
    plan.sorted.push_back(plan.nodes[n]);
    for (int m : plan.succ[n])
      if (--indegree[m] == 0) ready.push(m);
  }
}

void DiagramBuilder::CheckNoAlgebraicLoops(const Plan& plan, DiagnosticList& errors) const {
  if (static_cast<int>(plan.sorted.size()) == plan.num_outputs) return;
  // Some ports lie on or behind a cycle: each strongly connected component
  // with more than one port, or with a port that reads itself, is a loop.
  const std::vector<std::vector<int>>& succ = plan.succ;
  std::vector<int> comp;
  const std::vector<std::vector<int>> components = StronglyConnectedComponents(succ, &comp);
  for (size_t ci = 0; ci < components.size(); ++ci) {
    const std::vector<int>& c = components[ci];
    bool self = c.size() == 1 &&
                std::find(succ[c[0]].begin(), succ[c[0]].end(), c[0]) != succ[c[0]].end();
    if (c.size() < 2 && !self) continue;
    // One cycle through the component, from its first port in declaration
    // order, names its blocks in the order signals flow.
    const std::vector<int> path = CycleThrough(succ, comp, static_cast<int>(ci), c);
    const int start = path.front();
    std::string chain;
    std::vector<int> cycle_blocks;
    for (int v : path) {
      const Block& b = *blocks_[plan.nodes[v].block].block;
      chain += b.name() + "." + b.output(plan.nodes[v].port).name + " -> ";
      if (std::find(cycle_blocks.begin(), cycle_blocks.end(), plan.nodes[v].block) == cycle_blocks.end())
        cycle_blocks.push_back(plan.nodes[v].block);
    }
    {
      const Block& b = *blocks_[plan.nodes[start].block].block;
      chain += b.name() + "." + b.output(plan.nodes[start].port).name;
    }
    std::vector<std::string> names;
    for (int b : cycle_blocks) names.push_back(blocks_[b].block->name());
    errors.Add(ErrorKind::kAlgebraicLoop, blocks_[plan.nodes[start].block].loc,
               "algebraic loop through blocks " + JoinNames(names) + ": " + chain +
                   " (every block in it has direct feedthrough; break it "
                   "with a unit_delay, an integrator or a discrete block)");
  }
}

void DiagramBuilder::LayOutStates(const Plan& plan, Diagram& d) const {
  d.rates_ = plan.rates;
  d.layouts_.resize(plan.num_blocks);
  int x_off = 0, xd_off = 0, k_off = 0, mode_off = 0, out_off = 0, param_off = 0, param_count = 0;
  for (int b = 0; b < plan.num_blocks; ++b) {
    const Block& block = *blocks_[b].block;
    BlockLayout& l = d.layouts_[b];
    l.loc = blocks_[b].loc;
    l.group = blocks_[b].group;
    switch (plan.timing[b].level) {
      case Timing::kConstant:
        l.eval_class = EvalClass::kConstant;
        l.resolved_sample_time = SampleTime::Constant();
        break;
      case Timing::kDiscrete:
        l.eval_class = EvalClass::kDiscrete;
        l.rate = plan.timing[b].rate;
        l.resolved_sample_time = plan.rates[l.rate];
        break;
      case Timing::kHeld:
        l.eval_class = EvalClass::kHeld;
        l.resolved_sample_time = SampleTime::Inherited();
        break;
      default:
        l.eval_class = EvalClass::kContinuous;
        l.resolved_sample_time = SampleTime::Continuous();
        break;
    }
    l.x_offset = x_off;
    l.x_size = block.num_continuous_states();
    x_off += l.x_size;
    l.xd_offset = xd_off;
    l.xd_size = block.num_discrete_states();
    xd_off += l.xd_size;
    l.k_offset = k_off;
    l.k_size = block.num_run_constants();
    k_off += l.k_size;
    l.mode_offset = mode_off;
    mode_off += block.num_modes();
    l.input_begin = plan.input_begin[b];
    l.param_begin = param_count;
    for (int p = 0; p < block.num_outputs(); ++p) {
      l.output_offsets.push_back(out_off);
      out_off += block.output(p).width;
    }
    for (int p = 0; p < block.num_parameters(); ++p) {
      d.param_offsets_.push_back(param_off);
      param_off += static_cast<int>(block.parameter(p).value.size());
      ++param_count;
    }
    if (l.x_size > 0) d.continuous_state_blocks_.push_back(b);
    if (l.xd_size > 0) d.discrete_blocks_.push_back(b);
  }
  d.zero_region_offset_ = out_off;
  d.output_buffer_size_ = out_off + plan.max_input_width;
  d.num_continuous_states_ = x_off;
  d.num_discrete_states_ = xd_off;
  d.num_parameter_values_ = param_off;
  d.num_run_constants_ = k_off;
  d.num_modes_ = mode_off;
}

void DiagramBuilder::LayOutInputs(const Plan& plan, Diagram& d) const {
  d.drivers_ = plan.drivers;
  d.input_sources_.resize(plan.num_inputs);
  for (int b = 0; b < plan.num_blocks; ++b) {
    for (int i = 0; i < blocks_[b].block->num_inputs(); ++i) {
      PortRef src = plan.drivers[plan.input_begin[b] + i];
      d.input_sources_[plan.input_begin[b] + i] =
          src.block < 0 ? d.zero_region_offset_
                        : d.layouts_[src.block].output_offsets[src.port];
    }
  }
}

void DiagramBuilder::ScheduleDerivatives(const Plan& plan, Diagram& d) const {
  // Mark the continuous outputs the derivatives need: every input of a
  // block with continuous states, and, through direct feedthrough, what
  // those outputs read in turn.
  std::vector<char> needed(plan.num_outputs, 0);
  std::vector<int> work;
  auto need_driver = [&](int b, int in) {
    PortRef src = plan.drivers[plan.input_begin[b] + in];
    if (src.block < 0 || d.layouts_[src.block].eval_class != EvalClass::kContinuous) return;
    const int node = plan.output_begin[src.block] + src.port;
    if (!needed[node]) {
      needed[node] = 1;
      work.push_back(node);
    }
  };
  for (int b : d.continuous_state_blocks_)
    for (int in = 0; in < blocks_[b].block->num_inputs(); ++in) need_driver(b, in);
  while (!work.empty()) {
    const PortRef p = plan.nodes[work.back()];
    work.pop_back();
    for (int in : blocks_[p.block].block->output(p.port).feedthrough) need_driver(p.block, in);
  }
  for (const PortRef& p : d.sorted_outputs_)
    if (needed[plan.output_begin[p.block] + p.port]) d.rhs_outputs_.push_back(p);
}

int Diagram::FindBlock(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? -1 : it->second;
}

int Diagram::BlockOfContinuousState(int i) const {
  for (int b : continuous_state_blocks_) {
    const BlockLayout& l = layouts_[b];
    if (i >= l.x_offset && i < l.x_offset + l.x_size) return b;
  }
  return -1;
}

std::unique_ptr<Context> Diagram::CreateContext() const {
  return std::make_unique<Context>(*this);
}

}  // namespace blockflow
