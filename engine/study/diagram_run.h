// Load a diagram, override parameters, run it and read logged signals by
// name: what a GoogleTest case about a diagram needs, and what
// `blockflow test` is built on. The block types come from the registry
// given; blocks/testing.h gives runs of the built-in ones:
//
//   DiagramRun run = BuiltinDiagramRun("diagrams/fig3_smc_leso.yaml");
//   run.Set("ctrl.k", {4.0});             // a context parameter, per run
//   run.Log("plant.accel");               // log more than the diagram does
//   run.Run();
//   std::vector<double> roll = run.Signal("plant.angles[0]");
//   EXPECT_NEAR(roll.back(), 57 * kDeg, 2 * kDeg);
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blockflow/engine/context.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/logs/log_formats.h"
#include "blockflow/engine/registry.h"
#include "blockflow/engine/signal_ref.h"

namespace blockflow {

// What a log file says of the diagram (engine/logs/log_formats.h): its
// file, name, text (at most kMaxLoggedYamlBytes of it, the file as it was
// read: overlays and --set are not in it; `yaml` in its place when given,
// the text a diagram was loaded from) and its channel labels.
inline constexpr size_t kMaxLoggedYamlBytes = size_t{16} << 20;
LogMetadata MetadataOf(const LoadedDiagram& loaded, const std::string* yaml = nullptr);

// The files a loaded diagram was read from (the diagram, its overlays, its
// subsystems): what an output must never replace (PrepareOutputFile).
std::vector<std::string> InputsOf(const LoadedDiagram& loaded, const LoadOptions& load);

class DiagramRun {
 public:
  // Loads `path` with the types of `registry` (only needed while it
  // loads). Throws InputError.
  DiagramRun(const std::string& path, const BlockRegistry& registry, const LoadOptions& options = {});
  ~DiagramRun();
  DiagramRun(DiagramRun&&) noexcept;
  DiagramRun& operator=(DiagramRun&&) noexcept;

  const LoadedDiagram& loaded() const { return loaded_; }
  SimulationOptions& options() { return loaded_.options; }

  // Names of parameters and signals are read by ParseSignalRef
  // (engine/signal_ref.h): "ctrl.k[-1]", "x.y[abc]" or "x.y[1" are refused
  // with std::invalid_argument saying why.

  // Overrides a numeric parameter of a block ("ctrl.k", or "ctrl.k[1]" for
  // one entry) in this run's context. Throws std::invalid_argument.
  DiagramRun& Set(const std::string& name, const std::vector<double>& value);
  // Logs a signal ("plant.accel" or "plant.accel[1]"; the whole port is
  // logged) in addition to the diagram's log. Throws std::invalid_argument
  // for an unknown port or an index beyond its width.
  DiagramRun& Log(const std::string& signal);

  // Runs from t = 0 to t_end; throws SimulationError (the rows logged up to
  // the failure stay readable).
  void Run();

  const MemorySink& sink() const { return sink_; }
  const std::vector<double>& times() const { return sink_.times(); }
  // A logged column by name: "plant.angles[0]", or "thrust.y" for a port of
  // width 1. Throws std::invalid_argument naming the logged columns.
  std::vector<double> Signal(const std::string& name) const;
  bool HasSignal(const std::string& name) const;

 private:
  // The column name of a signal ("x.y" -> "x.y[0]"). Throws
  // std::invalid_argument for a malformed name.
  // The log's column of a signal name, through a subsystem's exposed
  // outputs (LoadedDiagram::exposed_outputs).
  std::string ColumnName(const std::string& name) const;
  SignalRef Resolve(SignalRef ref) const;

  LoadedDiagram loaded_;
  // Parameter overrides, applied to a fresh context at every Run().
  struct Override {
    int block, param, index;  // index -1: the whole parameter
    std::vector<double> value;
  };
  std::vector<Override> overrides_;
  std::vector<PortRef> log_;
  MemorySink sink_;
};

}  // namespace blockflow
