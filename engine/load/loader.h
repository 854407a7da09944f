// Loads a YAML diagram (docs/format.md) into a checked Diagram.
//
// The loader is strict and reports every problem at once, each citing
// file:line:column: YAML syntax, the file_format, unknown keys, block
// types and parameters (with the closest known name), missing or
// out-of-range values, units, expressions, subsystem includes, and then
// everything DiagramBuilder::Build() checks.
//
// Stages: parse each file into a raw tree that keeps the position of every
// item; apply overlays (--params files, --set values); elaborate
// (evaluate parameters, convert values, inline subsystems with ids
// "instance/block"); infer widths; construct the blocks through the
// registry; build. The diagram's `plugins:` are loaded before any block
// type is looked up, into a copy of the registry given.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "blockflow/engine/diagram.h"
#include "blockflow/engine/registry.h"
#include "blockflow/engine/simulation_options.h"

namespace blockflow {

struct LoadOptions {
  // YAML overlays applied in order (`--params FILE`): `parameters:` entries
  // replace diagram parameters; a block given with a `type` replaces the
  // block of that id, a block without one merges its parameters into it;
  // `t_end`, `solver`, `log` and `log_dt` replace the diagram's.
  std::vector<std::string> overlay_files;
  // "block.param=value", "subsystem.param=value" or "param=value" (a diagram
  // parameter); the value is YAML ("3", "[1, 2]", "57 deg").
  std::vector<std::string> sets;
  std::optional<double> t_end;
  // "block.port" signals to log in place of the diagram's `log:` list
  // (`blockflow run --log`); its log_dt is kept.
  std::vector<std::string> log;
  // Files larger than this are refused (kFileTooLarge).
  size_t max_file_bytes = 8u << 20;
  // So are diagrams whose parameters and block parameters hold more numbers
  // than this in all, subsystems included (about what a file of
  // max_file_bytes holds when written out): YAML aliases let a small file
  // repeat one long list in many places.
  size_t max_numbers = 1u << 20;
  // Subsystems nest at most this deep (a file including a file ...), and a
  // diagram holds at most max_blocks blocks once every subsystem is
  // expanded. Both are checked on the files alone, before anything is
  // expanded: a file that uses the next one twice, thirty times over, would
  // otherwise ask for 2^30 blocks.
  int max_subsystem_depth = 64;
  size_t max_blocks = 250000;
  // Whether the `plugins:` a diagram or an overlay names are loaded
  // (engine/plugin.h). Loading a plugin runs its code, so it needs the
  // user's consent (`--allow-plugins`); without it, a diagram that names a
  // plugin the registry does not already hold is refused, with a message
  // that says how to allow it. A plugin loaded beforehand (`--plugin LIB`)
  // satisfies the diagram's entry for the same file.
  bool allow_plugins = false;
  // Run compiled (`--compiled`, docs/compiled.md): sets the loaded
  // options' `compiled`.
  bool compiled = false;
  // Told of each plugin just before it is loaded: its resolved path and the
  // entry that names it (the program prints them).
  std::function<void(const std::string& path, const SourceLoc& named_at)> before_plugin;
};

// A subsystem instance of a loaded diagram: its blocks are the diagram's
// blocks whose ids start with "<id>/".
struct SubsystemInstance {
  std::string id;    // flat: "roll", or "outer/inner" when nested
  std::string file;  // the file it was read from
};

struct LoadedDiagram {
  std::string file;
  std::string name;
  std::string description;
  std::unique_ptr<Diagram> diagram;
  SimulationOptions options;
  std::vector<PortRef> log_signals;
  // The names the diagram gives the channels it logs (`log: labels:`), by
  // column: "plant.angles[0]" -> "roll". CsvSink writes them in its
  // "# labels:" line; plots name their lines by them (docs/format.md).
  std::map<std::string, std::string> column_labels;
  std::vector<SubsystemInstance> subsystems;  // sorted by id
  // Each subsystem instance's exposed outputs, "INSTANCE.name", and the
  // output port each stands for, "block.port" ("meter.energy" ->
  // "meter/energy.y"): what a test or a run names is looked up here first.
  std::map<std::string, std::string> exposed_outputs;
  // What the diagram may run with but a reader should know: direct rate
  // crossings under `rate_transitions: warning` (docs/semantics.md).
  // `blockflow check` and `run` print them.
  std::vector<Diagnostic> warnings;
};

// Throws InputError with every problem found.
LoadedDiagram LoadDiagram(const std::string& path, const BlockRegistry& registry,
                          const LoadOptions& options = {});

// A diagram's own parameters (`parameters:`, "Kp") given other values
// without loading the diagram again: what a study needs to vary them run
// by run (engine/study/sweep.h, tune.h). Derive() evaluates the diagram's
// expressions as LoadDiagram would under `--set Kp=value` (the diagram's
// parameters, the blocks' `= expressions`, the subsystems' parameters:,
// with every value checked against its block parameter's spec), and
// returns the block parameters that use the given parameters, directly or
// through other parameters and subsystems. Nothing is constructed or
// built: the study sets the values into each run's context. The files are
// read once, by the constructor. Not safe to call from several threads.
class ParameterDeriver {
 public:
  // One block parameter that uses a derived parameter, in flat names
  // ("roll/ctrl", "k").
  struct Value {
    std::string block, param;
    std::vector<double> value;
    SourceLoc loc;  // the parameter's entry in its file
  };
  struct Derivation {
    std::vector<Value> values;
    // The diagram's settings that use them: "t_end", "log_dt", "solver".
    std::vector<std::string> settings;
  };

  // Reads the diagram as LoadDiagram does (its overlays, --set values and
  // plugins too); throws InputError as it would.
  ParameterDeriver(const std::string& path, const BlockRegistry& registry,
                   const LoadOptions& options = {});
  ~ParameterDeriver();

  // The diagram's parameters, and one's value as loaded (nullptr if none).
  std::vector<std::string> names() const;
  const ParamValue* nominal(const std::string& name) const;
  // With `values` in place of the diagram's parameters of those names.
  // Throws InputError with every problem (an unknown name, a value a block
  // parameter refuses), as LoadDiagram would.
  Derivation Derive(const std::map<std::string, double>& values) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The same from text; `file` names it in messages and is where subsystem
// files are looked up from (its directory).
LoadedDiagram LoadDiagramFromString(const std::string& yaml, const std::string& file,
                                    const BlockRegistry& registry,
                                    const LoadOptions& options = {});

}  // namespace blockflow
