#include "engine/testing.h"

#include <algorithm>
#include <stdexcept>

#include "blocks/register.h"
#include "engine/context.h"
#include "engine/simulator.h"

namespace blockflow {

namespace {

// Splits "block.port[i]" into its port path and index (-1 when absent).
void SplitSignal(const std::string& name, std::string* path, int* index) {
  *index = -1;
  *path = name;
  size_t open = name.rfind('[');
  if (open != std::string::npos && name.back() == ']') {
    *path = name.substr(0, open);
    *index = std::stoi(name.substr(open + 1, name.size() - open - 2));
  }
}

PortRef FindPort(const Diagram& d, const std::string& path) {
  size_t dot = path.rfind('.');
  if (dot == std::string::npos)
    throw std::invalid_argument("a signal is block.port, got '" + path + "'");
  const int b = d.FindBlock(path.substr(0, dot));
  if (b < 0) throw std::invalid_argument("no block '" + path.substr(0, dot) + "'");
  const int p = d.block(b).FindOutput(path.substr(dot + 1));
  if (p < 0)
    throw std::invalid_argument("block '" + path.substr(0, dot) + "' has no output '" +
                                path.substr(dot + 1) + "'");
  return {b, p};
}

}  // namespace

DiagramRun::DiagramRun(const std::string& path, const LoadOptions& options,
                       const BlockRegistry* registry) {
  if (!registry) {
    own_registry_ = std::make_unique<BlockRegistry>(BuiltinBlockRegistry());
    registry = own_registry_.get();
  }
  loaded_ = LoadDiagram(path, *registry, options);
  log_ = loaded_.log_signals;
}

DiagramRun::~DiagramRun() = default;
DiagramRun::DiagramRun(DiagramRun&&) noexcept = default;
DiagramRun& DiagramRun::operator=(DiagramRun&&) noexcept = default;

DiagramRun& DiagramRun::Set(const std::string& name, const std::vector<double>& value) {
  std::string path;
  int index = -1;
  SplitSignal(name, &path, &index);
  size_t dot = path.rfind('.');
  if (dot == std::string::npos) throw std::invalid_argument("a parameter is block.param");
  const Diagram& d = *loaded_.diagram;
  const int b = d.FindBlock(path.substr(0, dot));
  if (b < 0) throw std::invalid_argument("no block '" + path.substr(0, dot) + "'");
  const int p = d.block(b).FindParameter(path.substr(dot + 1));
  if (p < 0)
    throw std::invalid_argument("block '" + path.substr(0, dot) + "' keeps no parameter '" +
                                path.substr(dot + 1) + "' in its context");
  if (index >= 0 && value.size() != 1) throw std::invalid_argument(name + " takes one value");
  // Try it on a scratch context, so that a bad size fails here.
  std::unique_ptr<Context> scratch = d.CreateContext();
  if (index >= 0) scratch->SetParameterElement(b, p, index, value[0]);
  else scratch->SetParameter(b, p, value);
  overrides_.push_back({b, p, index, value});
  return *this;
}

DiagramRun& DiagramRun::Log(const std::string& signal) {
  std::string path;
  int index = -1;
  SplitSignal(signal, &path, &index);
  PortRef port = FindPort(*loaded_.diagram, path);
  if (std::find(log_.begin(), log_.end(), port) == log_.end()) log_.push_back(port);
  return *this;
}

void DiagramRun::Run() {
  std::unique_ptr<Context> context = loaded_.diagram->CreateContext();
  for (const Override& o : overrides_) {
    if (o.index >= 0) context->SetParameterElement(o.block, o.param, o.index, o.value[0]);
    else context->SetParameter(o.block, o.param, o.value);
  }
  Simulator sim(*loaded_.diagram, loaded_.options, std::move(context));
  sim.SetLog(log_, &sink_);
  sim.Run();
}

std::string DiagramRun::ColumnName(const std::string& name) const {
  if (name.empty() || name.back() == ']') return name;
  return name + "[0]";
}

bool DiagramRun::HasSignal(const std::string& name) const {
  return sink_.FindColumn(ColumnName(name)) >= 0;
}

std::vector<double> DiagramRun::Signal(const std::string& name) const {
  const int c = sink_.FindColumn(ColumnName(name));
  if (c < 0) {
    std::string list;
    for (const std::string& col : sink_.columns()) list += (list.empty() ? "" : ", ") + col;
    throw std::invalid_argument("'" + name + "' is not logged; the logged columns are: " + list);
  }
  return sink_.Column(c);
}

}  // namespace blockflow
