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
      Choice("type", "all", {"cvode", "ode4"}, &SolverConfig::type,
             "cvode: variable step (SUNDIALS CVODE); ode4: fixed-step Runge-Kutta 4"),
      Choice("method", "cvode", {"bdf", "adams"}, &SolverConfig::method,
             "BDF (stiff problems) or Adams-Moulton (non-stiff)"),
      Choice("iteration", "cvode", {"newton", "fixed_point"}, &SolverConfig::iteration,
             "Newton with a dense linear solver, or fixed point (no matrix)"),
      Number("rtol", "cvode", "", {Constraint::Positive(), false}, &SolverConfig::rtol, "relative tolerance"),
      Number("atol", "cvode", "any", {Constraint::Positive(), false}, &SolverConfig::atol,
             "absolute tolerance, in the states' units"),
      Number("max_step", "cvode", "s", {Constraint::NonNegative(), false}, &SolverConfig::max_step,
             "the longest step; 0: no limit"),
      Number("max_num_steps", "all", "", {Constraint::Range(1, 2147483647.0), true}, &SolverConfig::max_num_steps,
             "the most solver steps between two major steps"),
      Number("h", "ode4", "s", {Constraint::Positive(), false}, &SolverConfig::h,
             "the step; an interval between major steps that h does not divide takes shorter steps"),
      Choice("restart", "cvode", {"on_change", "always"}, &SolverConfig::restart,
             "restart at a major step only when a held output changed there, or at every one"),
  };
  return options;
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
