#include "blockflow/engine/study/diagram_parameters.h"

#include <map>
#include <sstream>
#include <stdexcept>

#include "blockflow/engine/study/batch.h"

namespace blockflow {

namespace {

std::string Shown(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

}  // namespace

DiagramParameters::DiagramParameters(const std::string& diagram, const BlockRegistry& registry,
                                     const LoadOptions& load, const Diagram& built,
                                     std::vector<std::string> names, std::vector<SourceLoc> locs,
                                     DiagnosticList& errors)
    : names_(std::move(names)), built_(&built) {
  if (names_.empty()) return;
  deriver_ = std::make_unique<ParameterDeriver>(diagram, registry, load);
  const std::vector<std::string> known = deriver_->names();
  std::vector<bool> known_number(names_.size(), false);
  for (size_t k = 0; k < names_.size(); ++k) {
    const ParamValue* v = deriver_->nominal(names_[k]);
    bool ok = true;
    if (!v) {
      errors.Add(ErrorKind::kUnknownParameter, locs[k],
                 "the diagram has no parameter '" + names_[k] + "'" + DidYouMean(names_[k], known) +
                     " (its parameters: " + JoinNames(known) + "; a block's parameter is written block.param)");
      ok = false;
    } else if (v->shape == ParamValue::Shape::kString || v->size() != 1) {
      errors.Add(ErrorKind::kBadValue, locs[k],
                 "the diagram parameter '" + names_[k] + "' is not one number (it has " +
                     std::to_string(v->size()) + " values): a study varies a number");
      ok = false;
    }
    nominal_.push_back(ok ? v->data[0] : 0.0);
    known_number[k] = ok;
  }
  // What each one reaches, at its own value: nothing fixed at build time.
  std::map<std::string, size_t> index;  // "block.param" -> target
  for (size_t k = 0; k < names_.size(); ++k) {
    if (!known_number[k]) continue;
    const ParameterDeriver::Derivation d = deriver_->Derive({{names_[k], nominal_[k]}});
    for (const std::string& setting : d.settings)
      errors.Add(ErrorKind::kBadValue, locs[k],
                 "cannot vary '" + names_[k] + "': the diagram's " + setting +
                     " uses it, and is the same for every run of a study (run the diagram with --set " +
                     names_[k] + "=... once per value instead)");
    for (const ParameterDeriver::Value& v : d.values) {
      const std::string name = v.block + "." + v.param;
      const int b = built.FindBlock(v.block);
      const int p = b < 0 ? -1 : built.block(b).FindParameter(v.param);
      if (p < 0) {
        errors.Add(ErrorKind::kBadValue, locs[k],
                   "cannot vary '" + names_[k] + "': it reaches block '" + v.block + "'" +
                       (b < 0 ? "" : " (" + built.block(b).type_name() + ")") + ", parameter '" + v.param +
                       "', which the block does not keep in its context: it is fixed when the diagram is "
                       "built (a width, a sample time, a choice); run the diagram with --set " + names_[k] +
                       "=... once per value instead");
        continue;
      }
      if (index.emplace(name, targets_.size()).second) targets_.push_back({b, p, name});
    }
  }
  // Derive() returns the values in the order the loader meets them.
  if (errors.empty()) {
    std::map<std::string, double> nominal;
    for (size_t k = 0; k < names_.size(); ++k) nominal[names_[k]] = nominal_[k];
    const ParameterDeriver::Derivation all = deriver_->Derive(nominal);
    std::vector<Target> ordered;
    for (const ParameterDeriver::Value& v : all.values) ordered.push_back(targets_.at(index.at(v.block + "." + v.param)));
    targets_ = std::move(ordered);
  }
}

DiagramParameters::~DiagramParameters() = default;

std::vector<std::vector<double>> DiagramParameters::Derive(const std::vector<double>& values) const {
  std::map<std::string, double> given;
  for (size_t k = 0; k < names_.size(); ++k) given[names_[k]] = values.at(k);
  const ParameterDeriver::Derivation d = deriver_->Derive(given);
  if (d.values.size() != targets_.size()) throw std::logic_error("a derivation reached other parameters");
  std::vector<std::vector<double>> out;
  for (size_t t = 0; t < targets_.size(); ++t) {
    const Target& target = targets_[t];
    const ParameterDecl& decl = built_->block(target.block).parameter(target.param);
    const std::vector<double>& v = d.values[t].value;
    if (v.size() != 1 && v.size() != decl.value.size())
      throw std::invalid_argument("gives " + target.name + " " + std::to_string(v.size()) +
                                  " values, where the diagram was built with " +
                                  std::to_string(decl.value.size()) + ": a length is fixed when it is built");
    for (double x : v)
      if (std::string problem = decl.rule.Check(x); !problem.empty())
        throw std::invalid_argument("gives " + target.name + " = " + Shown(x) + ", which " + problem);
    out.push_back(v);
  }
  return out;
}

void DiagramParameters::Apply(const std::vector<std::vector<double>>& derived, Context& context) const {
  for (size_t t = 0; t < targets_.size(); ++t)
    context.SetParameter(targets_[t].block, targets_[t].param, derived[t]);
}

void DiagramParameters::DeclareTunable(SimulationOptions& options) const {
  for (const Target& t : targets_) blockflow::DeclareTunable(*built_, {t.name, t.block, t.param, -1}, options);
}

}  // namespace blockflow
