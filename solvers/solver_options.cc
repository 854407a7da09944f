#include "blockflow/solvers/solver_options.h"

#include <sstream>

namespace blockflow {

namespace {

std::string Text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// A choice option over an enum, from its names in enum order.
template <class E>
SolverOption Choice(std::string name, std::string applies_to, std::vector<std::string> choices, E SolverConfig::*member,
                    std::string doc) {
  SolverOption o;
  o.name = std::move(name);
  o.kind = SolverOption::Kind::kChoice;
  o.choices = choices;
  o.applies_to = std::move(applies_to);
  o.doc = std::move(doc);
  o.get = [choices, member](const SolverConfig& c) { return choices.at(static_cast<size_t>(c.*member)); };
  o.set_choice = [choices, member](SolverConfig& c, const std::string& v) {
    for (size_t i = 0; i < choices.size(); ++i)
      if (choices[i] == v) c.*member = static_cast<E>(i);
  };
  return o;
}

template <class T>
SolverOption Number(std::string name, std::string applies_to, std::string unit, ValueRule rule, T SolverConfig::*member,
                    std::string doc) {
  SolverOption o;
  o.name = std::move(name);
  o.kind = SolverOption::Kind::kNumber;
  o.unit = std::move(unit);
  o.rule = rule;
  o.applies_to = std::move(applies_to);
  o.doc = std::move(doc);
  o.get = [member](const SolverConfig& c) { return Text(static_cast<double>(c.*member)); };
  o.set_number = [member](SolverConfig& c, double v) { c.*member = static_cast<T>(v); };
  return o;
}

}  // namespace

const std::vector<SolverOption>& SolverOptions() {
  // The choices are in the order of their enums (solver_config.h).
  static const std::vector<SolverOption> options = {
      Choice("type", "all",
             {"auto", "ode45", "ode23", "ode78", "ode15s", "ode113", "ode23tb", "cvode", "ode1", "ode2", "ode3",
              "ode4", "ode5", "ode8"},
             &SolverConfig::type,
             "auto: ode45, switching to ode15s when stiff; ode45/ode23/ode78: explicit variable step (ARKODE "
             "ERKStep); ode15s/ode113: CVODE BDF/Adams; ode23tb: TR-BDF2 (ARKODE ARKStep); cvode: CVODE with "
             "`method`; ode1..ode8: fixed step h"),
      Choice("method", "cvode", {"bdf", "adams"}, &SolverConfig::method,
             "type cvode: BDF (stiff problems) or Adams-Moulton (non-stiff)"),
      Choice("iteration", "implicit", {"newton", "fixed_point"}, &SolverConfig::iteration,
             "Newton with a dense linear solver, or fixed point (no matrix)"),
      Number("rtol", "variable step", "", {Constraint::Positive(), false}, &SolverConfig::rtol,
             "relative tolerance"),
      Number("atol", "variable step", "any", {Constraint::Positive(), false}, &SolverConfig::atol,
             "absolute tolerance, in the states' units"),
      Number("max_step", "variable step", "s", {Constraint::NonNegative(), false}, &SolverConfig::max_step,
             "the longest step; 0: no limit"),
      Number("initial_step", "variable step", "s", {Constraint::NonNegative(), false},
             &SolverConfig::initial_step, "the first step after a start; 0: the solver's estimate"),
      Number("max_num_steps", "all", "", {Constraint::Range(1, 2147483647.0), true}, &SolverConfig::max_num_steps,
             "the most solver steps between two major steps"),
      Number("h", "fixed step", "s", {Constraint::Positive(), false}, &SolverConfig::h,
             "the step; an interval between major steps that h does not divide takes shorter steps"),
      Choice("restart", "all", {"on_change", "always"}, &SolverConfig::restart,
             "restart at a major step only when a held output changed there, or at every one"),
      Choice("zero_crossing", "all", {"local", "off"}, &SolverConfig::zero_crossing,
             "local: each block's own zero_crossing setting (on by default); off: no zero-crossing detection"),
      Number("max_consecutive_crossings", "all", "", {Constraint::Range(1, 2147483647.0), true},
             &SolverConfig::max_consecutive_crossings,
             "the most zero crossings in a row at one time (within 1e-12 s relative) before the run stops"),
  };
  return options;
}

const std::vector<SolverDescription>& SolverDescriptions() {
  // In the order of the type option's choices.
  static const std::vector<SolverDescription> solvers = {
      {"auto", "variable", "explicit", "ode45, switching to ode15s when the problem proves stiff",
       "ARKODE, CVODE"},
      {"ode45", "variable", "explicit", "Dormand-Prince 5(4)", "ARKODE ERKStep"},
      {"ode23", "variable", "explicit", "Bogacki-Shampine 3(2)", "ARKODE ERKStep"},
      {"ode78", "variable", "explicit", "Fehlberg 8(7), 13 stages", "ARKODE ERKStep"},
      {"ode15s", "variable", "implicit", "BDF, orders 1-5 (Newton, dense)", "CVODE"},
      {"ode113", "variable", "implicit", "Adams-Moulton, orders 1-12", "CVODE"},
      {"ode23tb", "variable", "implicit", "TR-BDF2 (ESDIRK, 3 stages, order 2)", "ARKODE ARKStep"},
      {"cvode", "variable", "implicit", "CVODE with `method` (bdf or adams)", "CVODE"},
      {"ode1", "fixed", "explicit", "Euler, order 1", "blockflow (table)"},
      {"ode2", "fixed", "explicit", "Heun, order 2", "blockflow (ARKODE table)"},
      {"ode3", "fixed", "explicit", "Bogacki-Shampine, order 3", "blockflow (ARKODE table)"},
      {"ode4", "fixed", "explicit", "classical Runge-Kutta, order 4", "blockflow"},
      {"ode5", "fixed", "explicit", "Dormand-Prince, order 5", "blockflow (ARKODE table)"},
      {"ode8", "fixed", "explicit", "Fehlberg, order 8", "blockflow (ARKODE table)"},
  };
  return solvers;
}

const SolverOption* FindSolverOption(const std::string& name) {
  for (const SolverOption& o : SolverOptions())
    if (o.name == name) return &o;
  return nullptr;
}

std::vector<std::string> SolverOptionNames() {
  std::vector<std::string> names;
  for (const SolverOption& o : SolverOptions()) names.push_back(o.name);
  return names;
}

}  // namespace blockflow
