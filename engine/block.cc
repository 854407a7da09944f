#include "blockflow/engine/block.h"

#include "blockflow/engine/descriptor.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace blockflow {

std::string SampleTime::ToString() const {
  std::ostringstream os;
  switch (kind) {
    case Kind::kContinuous: return "continuous";
    case Kind::kConstant: return "constant";
    case Kind::kInherited: return "inherited";
    case Kind::kDiscrete:
      os.precision(12);
      os << "discrete " << period;
      if (offset != 0.0) os << " offset " << offset;
      return os.str();
  }
  return "?";
}

Block::Block(std::string name, std::string type_name) : decl_(std::make_unique<Declarations>()) {
  decl_->name = std::move(name);
  decl_->type_name = std::move(type_name);
}

int Block::FindInput(const std::string& name) const {
  for (int i = 0; i < num_inputs(); ++i)
    if (decl_->inputs[i].name == name) return i;
  return -1;
}

int Block::FindOutput(const std::string& name) const {
  for (int i = 0; i < num_outputs(); ++i)
    if (decl_->outputs[i].name == name) return i;
  return -1;
}

int Block::FindParameter(const std::string& name) const {
  for (int i = 0; i < num_parameters(); ++i)
    if (decl_->parameters[i].name == name) return i;
  return -1;
}

void Block::CalcDerivatives(const BlockContext&, double* xdot) const {
  std::fill(xdot, xdot + decl_->num_continuous_states, 0.0);
}

void Block::CalcDiscreteUpdate(const BlockContext& c, double* xd_next,
                               AbstractState*) const {
  std::copy(c.discrete_state(), c.discrete_state() + decl_->num_discrete_states,
            xd_next);
}

void Block::CalcZeroCrossings(const BlockContext&, double* g) const {
  std::fill(g, g + num_zero_crossings(), 1.0);
}

void Block::UpdateModes(const BlockContext&, const int*, double*, double*) const {}

void Block::CalcMajorStepUpdate(const BlockContext&, AbstractState*) const {}

void Block::DeclareMajorStepUpdate(double period, bool restarts_solver) {
  if (!(period >= 0.0) || !std::isfinite(period))
    throw std::logic_error("a major-step update period is finite and >= 0");
  decl_->update_period = period;
  decl_->update_restarts = restarts_solver;
}

void Block::DeclareZeroCrossings(std::vector<int> directions, int num_modes, bool located) {
  for (int d : directions)
    if (d < -1 || d > 1) throw std::logic_error("a zero-crossing direction is -1, 0 or +1");
  if (num_modes < 0) throw std::logic_error("num_modes must be >= 0");
  decl_->zc_directions = std::move(directions);
  decl_->num_modes = num_modes;
  decl_->zc_located = located;
}

namespace {
void FillInitial(const BlockContext& c, int param, int param_size, int n,
                 double* out) {
  if (param < 0) {
    std::fill(out, out + n, 0.0);
    return;
  }
  const double* v = c.parameter(param);
  for (int i = 0; i < n; ++i) out[i] = param_size == 1 ? v[0] : v[i];
}
}  // namespace

void Block::SetInitialState(const BlockContext& c, double* x0, double* xd0,
                            AbstractState*) const {
  auto size_of = [&](int p) {
    return p < 0 ? 0 : static_cast<int>(decl_->parameters[p].value.size());
  };
  FillInitial(c, decl_->continuous_initial_parameter,
              size_of(decl_->continuous_initial_parameter), decl_->num_continuous_states, x0);
  FillInitial(c, decl_->discrete_initial_parameter,
              size_of(decl_->discrete_initial_parameter), decl_->num_discrete_states, xd0);
}

namespace {
void CheckMaxWidth(const std::string& port, int width) {
  if (width > kMaxPortWidth)
    throw std::invalid_argument("port '" + port + "' would be " + std::to_string(width) +
                                " wide; a port is at most " + std::to_string(kMaxPortWidth) +
                                " wide");
}
}  // namespace

int Block::DeclareInputPort(std::string name, int width, bool optional) {
  if (width < 1) throw std::logic_error("input width must be >= 1");
  CheckMaxWidth(name, width);
  decl_->inputs.push_back({std::move(name), width, optional});
  return num_inputs() - 1;
}

int Block::DeclareOutputPort(std::string name, int width,
                             std::vector<int> feedthrough) {
  if (width < 1) throw std::logic_error("output width must be >= 1");
  CheckMaxWidth(name, width);
  for (int i : feedthrough)
    if (i < 0 || i >= num_inputs())
      throw std::logic_error("feedthrough names an undeclared input");
  decl_->outputs.push_back({std::move(name), width, std::move(feedthrough)});
  return num_outputs() - 1;
}

namespace {
void CheckInitialSize(const std::vector<ParameterDecl>& params, int p, int n) {
  if (p < 0) return;
  size_t s = params.at(p).value.size();
  if (s != 1 && s != static_cast<size_t>(n))
    throw std::logic_error("initial-state parameter '" + params.at(p).name +
                           "' must have 1 or " + std::to_string(n) + " values");
}
}  // namespace

void Block::DeclareContinuousState(int n, int initial_parameter) {
  CheckInitialSize(decl_->parameters, initial_parameter, n);
  decl_->num_continuous_states = n;
  decl_->continuous_initial_parameter = initial_parameter;
}

void Block::DeclareDiscreteState(int n, int initial_parameter) {
  CheckInitialSize(decl_->parameters, initial_parameter, n);
  decl_->num_discrete_states = n;
  decl_->discrete_initial_parameter = initial_parameter;
}

int Block::DeclareParameter(std::string name, std::vector<double> value) {
  decl_->parameters.push_back({std::move(name), std::move(value), {}});
  return num_parameters() - 1;
}

std::vector<double> Block::CheckedParameter(const ParamSpec& spec, std::vector<double> value,
                                            int size, std::string_view size_name) const {
  const ValueRule rule = spec.rule();
  for (size_t i = 0; i < value.size(); ++i) {
    if (std::string problem = rule.Check(value[i]); !problem.empty()) {
      if (value.size() > 1) problem += " (index " + std::to_string(i) + ")";
      // As the loader's checks: a whole number is a kind of value, the
      // rest a range (engine/load/values.cc).
      const bool whole =
          rule.integer && std::isfinite(value[i]) && value[i] != std::floor(value[i]);
      FailParameter(spec, whole ? ErrorKind::kBadValue : ErrorKind::kOutOfRange, problem);
    }
  }
  if (size > 0) {
    if (value.size() == 1) value.assign(size, value[0]);
    if (value.size() != static_cast<size_t>(size)) {
      const std::string n = std::to_string(size);
      const std::string expected = size_name.empty()         ? n
                                   : size_name.front() == '(' ? n + " " + std::string(size_name)
                                                              : std::string(size_name) + " = " + n;
      FailParameter(spec, ErrorKind::kWidthMismatch,
                    "has " + std::to_string(value.size()) + " values, expected 1 or " + expected);
    }
  }
  return value;
}

int Block::DeclareParameter(const ParamSpec& spec, std::vector<double> value, int size,
                            std::string_view size_name) {
  value = CheckedParameter(spec, std::move(value), size, size_name);
  decl_->parameters.push_back({spec.name, std::move(value), spec.rule()});
  return num_parameters() - 1;
}

void Block::FailParameter(const ParamSpec& spec, ErrorKind kind,
                          const std::string& problem) const {
  FailParameter(spec.name, kind, problem);
}

void Block::FailParameter(const std::string& parameter, ErrorKind kind,
                          const std::string& problem) const {
  throw ParameterError(name(), type_name(), parameter, kind, problem);
}

void Block::AdoptParameterRules(const BlockDescriptor& descriptor) {
  for (ParameterDecl& p : decl_->parameters) {
    const ParamSpec* spec = descriptor.FindParam(p.name);
    if (!spec) continue;
    p.rule = spec->rule();
  }
}

}  // namespace blockflow
