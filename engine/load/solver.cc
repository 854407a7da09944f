#include "blockflow/engine/load/solver.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "blockflow/engine/load/values.h"
#include "blockflow/solvers/solver_options.h"

namespace blockflow::loader_internal {

namespace {

void ReadChoice(const SolverOption& option, const RawEntry& p, SolverConfig& config, DiagnosticList& errors) {
  const std::string v = p.value.IsScalar() ? p.value.Scalar() : "";
  if (std::find(option.choices.begin(), option.choices.end(), v) == option.choices.end()) {
    errors.Add(ErrorKind::kBadValue, p.value_loc(),
               "solver " + p.key + ": expected one of " + JoinNames(option.choices) + ", got " + Describe(p.value));
    return;
  }
  option.set_choice(config, v);
}

void ReadNumber(const SolverOption& option, const RawEntry& p, const Scope& scope, SolverConfig& config,
                DiagnosticList& errors) {
  ParamValue v;
  if (!NodeToValue(p.value, p.origin, option.unit, scope, "solver " + p.key, &v, errors)) return;
  if (v.shape == ParamValue::Shape::kString || v.size() != 1) {
    errors.Add(ErrorKind::kBadValue, p.value_loc(), "solver " + p.key + ": expected a number");
    return;
  }
  const double d = v.data[0];
  if (std::string problem = option.rule.Check(d); !problem.empty()) {
    // A count says its range as whole numbers.
    if (option.rule.integer && option.rule.constraint.kind == Constraint::Kind::kRange) {
      std::ostringstream os;
      os.precision(12);
      os << "must be a whole number in [" << static_cast<long long>(option.rule.constraint.lo) << ", "
         << static_cast<long long>(option.rule.constraint.hi) << "], got " << d;
      problem = os.str();
    }
    errors.Add(ErrorKind::kOutOfRange, p.value_loc(), "solver " + p.key + ": " + problem);
    return;
  }
  option.set_number(config, d);
}

}  // namespace

void ParseSolver(const RawEntry& e, SimulationOptions& options, const Scope& scope, DiagnosticList& errors) {
  if (!e.value.IsMap()) {
    errors.Add(ErrorKind::kBadValue, e.value_loc(),
               "solver: must be a map such as {type: cvode, method: bdf, rtol: 1e-6}");
    return;
  }
  for (const RawEntry& p : MapEntries(e.value, e.origin, "solver", errors))
    ParseSolverOption(p, options, scope, errors);
}

void ParseSolverOption(const RawEntry& p, SimulationOptions& options, const Scope& scope, DiagnosticList& errors) {
  const SolverOption* option = FindSolverOption(p.key);
  if (!option) {
    errors.Add(ErrorKind::kUnknownKey, p.loc(),
               "unknown solver option '" + p.key + "'" + DidYouMean(p.key, SolverOptionNames()) +
                   "; options: " + JoinNames(SolverOptionNames()));
    return;
  }
  if (option->kind == SolverOption::Kind::kChoice) ReadChoice(*option, p, options.solver, errors);
  else ReadNumber(*option, p, scope, options.solver, errors);
}

}  // namespace blockflow::loader_internal
