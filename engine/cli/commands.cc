#include "engine/cli/commands.h"

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "engine/log_sink.h"
#include "engine/simulator.h"

namespace blockflow {

namespace fs = std::filesystem;

int RunCommand(RunArgs args, const BlockRegistry& registry) {
  if (args.t_end) args.load.t_end = args.t_end;
  LoadedDiagram loaded = LoadDiagram(args.diagram, registry, args.load);
  std::string out = args.out;
  if (out.empty()) {
    fs::create_directories("out");
    out = (fs::path("out") / fs::path(args.diagram).stem()).string() + ".csv";
  } else if (out != "-" && fs::path(out).has_parent_path()) {
    fs::create_directories(fs::path(out).parent_path());
  }
  CsvSink sink(out);
  Simulator sim(*loaded.diagram, loaded.options);
  sim.SetLog(loaded.log_signals, &sink);
  const auto start = std::chrono::steady_clock::now();
  try {
    sim.Run();
  } catch (const SimulationError& e) {
    std::cerr << "error: " << e.what() << "\n";
    if (out != "-") std::cerr << "the log up to the failure is in " << out << "\n";
    return 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!args.quiet) {
    SolverStats s = sim.solver_stats();
    std::cerr << "ran " << (loaded.name.empty() ? args.diagram : loaded.name) << " to t = "
              << loaded.options.t_end << " s: " << sim.num_major_steps() << " major steps, "
              << s.steps << " solver steps, " << s.rhs_evaluations << " rhs evaluations, "
              << std::setprecision(3) << wall << " s wall";
    if (out != "-") std::cerr << " -> " << out;
    std::cerr << "\n";
  }
  return 0;
}

int CheckCommand(const std::string& diagram, const LoadOptions& load, const BlockRegistry& registry) {
  LoadedDiagram loaded = LoadDiagram(diagram, registry, load);
  const Diagram& d = *loaded.diagram;
  std::cout << diagram << ": ok, " << d.num_blocks() << " blocks, "
            << d.num_continuous_states() << " continuous states, "
            << d.num_discrete_states() << " discrete states, rates:";
  if (d.rates().empty()) std::cout << " none";
  for (const SampleTime& r : d.rates()) std::cout << " " << r.ToString();
  std::cout << "\n";
  return 0;
}

namespace {
std::string TypeName(ParamType t) {
  switch (t) {
    case ParamType::kReal: return "real";
    case ParamType::kChannels: return "per-channel";
    case ParamType::kVector: return "vector";
    case ParamType::kMatrix: return "matrix";
    case ParamType::kInt: return "integer";
    case ParamType::kChoice: return "choice";
    case ParamType::kBool: return "bool";
    case ParamType::kSampleTime: return "sample time";
    case ParamType::kTable: return "table";
    case ParamType::kString: return "text";
  }
  return "?";
}
}  // namespace

int BlocksCommand(const std::string& type, const BlockRegistry& registry, std::ostream& os) {
  if (type.empty()) {
    size_t w = 0;
    for (const std::string& n : registry.TypeNames()) w = std::max(w, n.size());
    for (const std::string& n : registry.TypeNames())
      os << std::left << std::setw(static_cast<int>(w) + 2) << n
         << registry.Find(n)->descriptor.summary << "\n";
    return 0;
  }
  const BlockType* t = registry.Find(type);
  if (!t) {
    std::string close = ClosestName(type, registry.TypeNames());
    throw InputError(ErrorKind::kUnknownBlockType, SourceLoc{},
                     "unknown block type '" + type + "'" +
                         (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                         "; 'blockflow blocks' lists them");
  }
  const BlockDescriptor& d = t->descriptor;
  os << d.type << ": " << d.summary << "\n";
  if (!d.equations.empty()) os << "\n  " << d.equations << "\n";
  auto ports = [&](const char* title, const std::vector<PortSpec>& list) {
    if (list.empty()) return;
    os << "\n" << title << ":\n";
    for (const PortSpec& p : list)
      os << "  " << std::left << std::setw(14) << p.name << std::setw(18) << ("width " + p.width)
         << (p.optional ? "optional, reads 0 when unconnected. " : "") << p.doc << "\n";
  };
  ports("inputs", d.inputs);
  ports("outputs", d.outputs);
  os << "\nparameters:\n";
  for (const ParamSpec& p : d.params) {
    std::string unit = p.unit.empty() ? "-" : p.unit;
    std::string def = p.required ? "required" : (p.default_value.empty() ? "none" : "default " + p.default_value);
    std::string extra = p.constraint.ToString();
    if (!p.choices.empty()) {
      extra = "one of";
      for (const std::string& c : p.choices) extra += " " + c;
    }
    os << "  " << std::left << std::setw(14) << p.name << std::setw(13) << TypeName(p.type)
       << std::setw(9) << unit << std::setw(20) << def << std::setw(10) << extra << p.doc << "\n";
  }
  return 0;
}

}  // namespace blockflow
