#include "blockflow/engine/study/diagram_run.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "blockflow/engine/context.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/signal_ref.h"
#include "blockflow/engine/simulator.h"

namespace blockflow {

namespace {

// Parses a signal or parameter name; throws std::invalid_argument saying
// what is wrong with it.
SignalRef Parse(const std::string& name) {
  std::string why;
  std::optional<SignalRef> ref = ParseSignalRef(name, &why);
  if (!ref) throw std::invalid_argument(why);
  return *ref;
}

PortRef FindPort(const Diagram& d, const SignalRef& ref) {
  const int b = d.FindBlock(ref.block);
  if (b < 0) throw std::invalid_argument("no block '" + ref.block + "'");
  const int p = d.block(b).FindOutput(ref.port);
  if (p < 0) throw std::invalid_argument("block '" + ref.block + "' has no output '" + ref.port + "'");
  const int width = d.block(b).output(p).width;
  if (ref.index >= width)
    throw std::invalid_argument("'" + ref.ToString() + "': " + ref.block + "." + ref.port +
                                " has width " + std::to_string(width) + ", so its index is 0 to " +
                                std::to_string(width - 1));
  return {b, p};
}

}  // namespace

LogMetadata MetadataOf(const LoadedDiagram& loaded, const std::string* yaml) {
  LogMetadata meta;
  meta.diagram_file = loaded.file;
  meta.diagram_name = loaded.name;
  meta.diagram_yaml = yaml ? yaml->substr(0, kMaxLoggedYamlBytes) : ReadRegularFile(loaded.file, kMaxLoggedYamlBytes).text;
  meta.column_labels = loaded.column_labels;
  return meta;
}

std::vector<std::string> InputsOf(const LoadedDiagram& loaded, const LoadOptions& load) {
  std::vector<std::string> inputs = {loaded.file};
  inputs.insert(inputs.end(), load.overlay_files.begin(), load.overlay_files.end());
  for (const SubsystemInstance& s : loaded.subsystems) inputs.push_back(s.file);
  return inputs;
}

DiagramRun::DiagramRun(const std::string& path, const BlockRegistry& registry, const LoadOptions& options) {
  loaded_ = LoadDiagram(path, registry, options);
  log_ = loaded_.log_signals;
}

DiagramRun::~DiagramRun() = default;
DiagramRun::DiagramRun(DiagramRun&&) noexcept = default;
DiagramRun& DiagramRun::operator=(DiagramRun&&) noexcept = default;

DiagramRun& DiagramRun::Set(const std::string& name, const std::vector<double>& value) {
  const SignalRef ref = Parse(name);
  const int index = ref.index;
  const Diagram& d = *loaded_.diagram;
  const int b = d.FindBlock(ref.block);
  if (b < 0) throw std::invalid_argument("no block '" + ref.block + "'");
  const int p = d.block(b).FindParameter(ref.port);
  if (p < 0)
    throw std::invalid_argument("block '" + ref.block + "' keeps no parameter '" + ref.port +
                                "' in its context");
  if (index >= 0 && value.size() != 1) throw std::invalid_argument(name + " takes one value");
  // Try it on a scratch context, so that a bad size fails here.
  std::unique_ptr<Context> scratch = d.CreateContext();
  if (index >= 0) scratch->SetParameterElement(b, p, index, value[0]);
  else scratch->SetParameter(b, p, value);
  overrides_.push_back({b, p, index, value});
  return *this;
}

DiagramRun& DiagramRun::Log(const std::string& signal) {
  PortRef port = FindPort(*loaded_.diagram, Resolve(Parse(signal)));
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

SignalRef DiagramRun::Resolve(SignalRef ref) const {
  return ResolveAlias(loaded_.exposed_outputs, std::move(ref));
}

std::string DiagramRun::ColumnName(const std::string& name) const {
  SignalRef ref = Resolve(Parse(name));
  if (ref.index < 0) ref.index = 0;
  return ref.ToString();
}

bool DiagramRun::HasSignal(const std::string& name) const {
  if (!ParseSignalRef(name)) return false;
  return sink_.FindColumn(ColumnName(name)) >= 0;
}

std::vector<double> DiagramRun::Signal(const std::string& name) const {
  const int c = sink_.FindColumn(ColumnName(name));
  if (c < 0) {
    throw std::invalid_argument("'" + name + "' is not logged; the logged columns are: " + JoinNames(sink_.columns()));
  }
  return sink_.Column(c);
}

}  // namespace blockflow
