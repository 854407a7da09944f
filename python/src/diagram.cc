// load(), Diagram and Result (docs/python.md).
//
// A Diagram keeps what it was loaded from (a file, or the YAML text a
// Builder wrote) and how (the LoadOptions), so that run(t_end=, solver=,
// options=) is exactly `blockflow run --t-end T --set solver.type=S`: the
// diagram is loaded again with those overrides when they change anything,
// and a run is the CLI's run, bit for bit. A Result owns the rows in a
// MemorySink; its arrays are read-only views of that memory (no copy): t
// is (samples,), a port of width w is (samples, w) with a row stride of
// the log's width.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "blockflow/engine/files.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/logs/log_formats.h"
#include "blockflow/engine/study/diagram_run.h"
#include "blockflow/engine/signal_ref.h"
#include "blockflow/engine/simulator.h"
#include "blockflow/engine/tools/graph.h"
#include "blockflow/python/src/bindings.h"
#include "blockflow/python/src/engine_scope.h"
#include "blockflow/solvers/solver_options.h"

namespace blockflow::python {

namespace {

struct DiagramSource {
  std::string path;  // the file, or the name a Builder's text is known by
  std::string text;  // a Builder's YAML ("" for a file)
  LoadOptions load;
};

LoadedDiagram LoadFrom(const DiagramSource& source) {
  py::gil_scoped_release release;
  if (source.text.empty()) return LoadDiagram(source.path, Registry(), source.load);
  return LoadDiagramFromString(source.text, source.path, Registry(), source.load);
}

struct Result {
  MemorySink sink;
  std::map<std::string, std::string> exposed;  // LoadedDiagram::exposed_outputs
  std::map<std::string, std::string> labels;
  std::string diagram, solver;
  double t_end = 0.0;
  SolverStats stats;
  long major_steps = 0;
  std::string notes;
  std::string stop_reason = "t_end";  // or "failed", "interrupted"
  bool compiled = false;              // the run's schedule was compiled
  std::string failure;
  double wall_s = 0.0;
  LogMetadata meta;  // what a saved file says of the diagram
  std::vector<std::string> inputs;  // what a saved file must never replace (InputsOf)

  // The first column of a name and how many: "plant.angles" is its port's
  // columns, "plant.angles[1]" one; width -1 for one column read as (n,).
  std::pair<int, int> Columns(const std::string& name) const {
    std::string why;
    std::optional<SignalRef> ref = ParseSignalRef(name, &why);
    if (!ref) throw py::key_error(name + ": " + why);
    ref = ResolveAlias(exposed, std::move(*ref));
    const std::string port = ref->block + "." + ref->port;
    if (ref->index >= 0) {
      const int c = sink.FindColumn(ref->ToString());
      if (c < 0) throw py::key_error(NotLogged(name));
      return {c, -1};
    }
    const int first = sink.FindColumn(port + "[0]");
    if (first < 0) throw py::key_error(NotLogged(name));
    int width = 1;
    while (sink.FindColumn(port + "[" + std::to_string(width) + "]") == first + width) ++width;
    return {first, width};
  }
  std::string NotLogged(const std::string& name) const {
    std::string text = "'" + name + "' is not logged; the log holds ";
    const std::vector<std::string> ports = Ports();
    for (size_t i = 0; i < ports.size(); ++i) text += (i ? ", " : "") + ports[i];
    return text + (ports.empty() ? "nothing" : "") + " (log more with load(..., log=[...]))";
  }
  // The logged ports, in log order.
  std::vector<std::string> Ports() const {
    std::vector<std::string> ports;
    for (const std::string& c : sink.columns()) {
      const std::string port = c.substr(0, c.rfind('['));
      if (std::find(ports.begin(), ports.end(), port) == ports.end()) ports.push_back(port);
    }
    return ports;
  }
};

// A read-only array over the result's memory, kept alive by `owner`.
py::array View(py::handle owner, const double* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides) {
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array TimeArray(py::object self) {
  const Result& r = self.cast<const Result&>();
  const py::ssize_t n = static_cast<py::ssize_t>(r.sink.num_rows());
  return View(self, n ? r.sink.times().data() : nullptr, {n}, {static_cast<py::ssize_t>(sizeof(double))});
}

py::array SignalArray(py::object self, const std::string& name) {
  const Result& r = self.cast<const Result&>();
  auto [first, width] = r.Columns(name);
  const py::ssize_t n = static_cast<py::ssize_t>(r.sink.num_rows());
  const py::ssize_t row = static_cast<py::ssize_t>(r.sink.columns().size() * sizeof(double));
  const double* data = n ? r.sink.values().data() + first : nullptr;
  if (width < 0) return View(self, data, {n}, {row});
  return View(self, data, {n, width}, {row, static_cast<py::ssize_t>(sizeof(double))});
}

py::dict Stats(const Result& r) {
  py::dict d;
  d["major_steps"] = r.major_steps;
  d["steps"] = r.stats.steps;
  d["rhs_evaluations"] = r.stats.rhs_evaluations;
  d["jacobian_evaluations"] = r.stats.jacobian_evaluations;
  d["restarts"] = r.stats.restarts;
  d["failed_steps"] = r.stats.failed_steps;
  d["zero_crossings"] = r.stats.zero_crossings;
  d["wall_s"] = r.wall_s;
  d["notes"] = r.notes;
  return d;
}

class Diagram {
 public:
  explicit Diagram(DiagramSource source) : source_(std::move(source)) {
    loaded_ = std::make_shared<LoadedDiagram>(LoadFrom(source_));
  }

  const LoadedDiagram& loaded() const { return *loaded_; }
  const DiagramSource& source() const { return source_; }

  py::object Run(std::optional<double> t_end, std::optional<std::string> solver,
                 py::object options, std::optional<std::string> out, std::string format, bool compiled) {
    // Overrides as the command line gives them: --t-end, --set solver.NAME=...
    DiagramSource again = source_;
    if (t_end) again.load.t_end = t_end;
    if (solver) again.load.sets.push_back("solver.type=" + *solver);
    for (const std::string& s : SetTexts(options)) again.load.sets.push_back("solver." + s);
    std::shared_ptr<LoadedDiagram> loaded = loaded_;
    if (t_end || solver || !options.is_none()) loaded = std::make_shared<LoadedDiagram>(LoadFrom(again));
    auto result = std::make_unique<Result>();
    Result& r = *result;
    r.exposed = loaded->exposed_outputs;
    r.labels = loaded->column_labels;
    r.diagram = loaded->name;
    r.t_end = loaded->options.t_end;
    r.solver = FindSolverOption("type")->get(loaded->options.solver);
    r.meta = MetadataOf(*loaded, source_.text.empty() ? nullptr : &source_.text);
    r.inputs = InputsOf(*loaded, again.load);
    std::optional<SimulationError> failed;
    {
      EngineScope scope;  // releases the GIL; Ctrl-C stops the run
      SimulationOptions run_options = loaded->options;
      run_options.compiled = compiled;  // as --compiled (docs/compiled.md)
      Simulator sim(*loaded->diagram, run_options);
      // The file as `blockflow run --out` writes it, in its format
      // (engine/logs/log_formats.h), while the run goes.
      std::unique_ptr<LogSink> file;
      std::unique_ptr<TeeSink> tee;
      LogSink* sink = &r.sink;
      if (out) {
        PrepareOutputFile(*out, r.inputs);
        file = MakeLogSink(*out, CheckLogFormat(*out, format), r.meta);
        tee = std::make_unique<TeeSink>(r.sink, *file);
        sink = tee.get();
      }
      sim.SetLog(loaded->log_signals, sink);
      const auto start = std::chrono::steady_clock::now();
      try {
        sim.Run();
      } catch (const SimulationError& e) {
        failed = e;
        r.stop_reason = "failed";
        r.failure = e.what();
      } catch (const Interrupted& e) {
        r.stop_reason = "interrupted";
        r.failure = e.what();
      }
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      r.compiled = sim.compiled() != nullptr;  // got when the run started
      r.stats = sim.solver_stats();
      r.major_steps = sim.num_major_steps();
      r.notes = sim.solver_notes();
    }
    const bool interrupted = r.stop_reason == "interrupted";
    const std::string why = r.failure;
    py::object py_result = py::cast(std::move(result));
    if (failed) throw SimulationErrorWithResult(*failed, py_result);
    if (interrupted) RaiseInterrupted(why, py_result);
    return py_result;
  }

 private:
  DiagramSource source_;
  std::shared_ptr<LoadedDiagram> loaded_;
};

py::list Blocks(const Diagram& d) {
  py::list ids;
  const blockflow::Diagram& diagram = *d.loaded().diagram;
  for (int i = 0; i < diagram.num_blocks(); ++i) ids.append(diagram.block(i).name());
  return ids;
}

py::dict Ports(const Diagram& d) {
  py::dict ports;  // "block.port" -> width, every output
  const blockflow::Diagram& diagram = *d.loaded().diagram;
  for (int i = 0; i < diagram.num_blocks(); ++i) {
    const Block& b = diagram.block(i);
    for (int p = 0; p < b.num_outputs(); ++p) ports[py::str(b.name() + "." + b.output(p).name)] = b.output(p).width;
  }
  for (const auto& [exposed, port] : d.loaded().exposed_outputs) {
    const size_t dot = port.rfind('.');
    const int b = diagram.FindBlock(port.substr(0, dot));
    if (b >= 0) {
      const int p = diagram.block(b).FindOutput(port.substr(dot + 1));
      if (p >= 0) ports[py::str(exposed)] = diagram.block(b).output(p).width;
    }
  }
  return ports;
}

void Graph(const Diagram& d, const std::string& out) {
  const std::string dot = DiagramDot(d.loaded());
  py::gil_scoped_release release;
  WriteGraph(dot, out);
}

}  // namespace

void BindDiagram(py::module_& m) {
  py::class_<Result>(m, "Result", "One run's log and how it ended (docs/python.md)")
      .def_property_readonly("t", &TimeArray, "the logged times, s (read-only, no copy)")
      .def_property_readonly(
          "values",
          [](py::object self) {
            const Result& r = self.cast<const Result&>();
            const py::ssize_t n = static_cast<py::ssize_t>(r.sink.num_rows());
            const py::ssize_t w = static_cast<py::ssize_t>(r.sink.columns().size());
            return View(self, n && w ? r.sink.values().data() : nullptr, {n, w},
                        {static_cast<py::ssize_t>(w * sizeof(double)), static_cast<py::ssize_t>(sizeof(double))});
          },
          "every logged channel, (samples, columns), in the order of `columns` (read-only, no copy)")
      .def("__getitem__", &SignalArray, py::arg("signal"),
           "a port's channels as a (samples, width) array, or one channel ('plant.angles[0]') as (samples,)")
      .def("__contains__",
           [](const Result& r, const std::string& name) {
             try {
               r.Columns(name);
               return true;
             } catch (const py::key_error&) {
               return false;
             }
           })
      .def_property_readonly("columns", [](const Result& r) { return r.sink.columns(); },
                             "the log's columns after t, 'plant.angles[0]', ...")
      .def_property_readonly("signals", &Result::Ports, "the logged ports, in log order")
      .def("keys", &Result::Ports)
      .def_property_readonly("labels", [](const Result& r) { return r.labels; },
                             "the diagram's names of its logged channels ('plant.angles[0]' -> 'roll')")
      .def_property_readonly("stats", &Stats, "the solver's statistics and the wall time")
      .def_property_readonly("stop_reason", [](const Result& r) { return r.stop_reason; },
                             "'t_end', 'failed' or 'interrupted'")
      .def_property_readonly("failure", [](const Result& r) { return r.failure; },
                             "why the run stopped early ('' when it reached t_end)")
      .def(
          "save",
          [](const Result& r, py::object path, const std::string& format) {
            const std::string file = Path(path, "path");
            const std::string resolved = CheckLogFormat(file, format);
            PrepareOutputFile(file, r.inputs);
            py::gil_scoped_release release;
            WriteLogFile(r.sink, file, resolved, r.meta);
          },
          py::arg("path"), py::arg("format") = "",
          "writes the log as `blockflow run --out` would have: .csv, .mat (v7.3; format='mat5' for v5) "
          "or .h5, a failed run's rows with its failure")
      .def_property_readonly("diagram", [](const Result& r) { return r.diagram; })
      .def_property_readonly("solver", [](const Result& r) { return r.solver; })
      .def_property_readonly("t_end", [](const Result& r) { return r.t_end; })
      .def_property_readonly("compiled", [](const Result& r) { return r.compiled; },
                             "whether the run's schedule was compiled (run(compiled=True) and a compiler)")
      .def("__len__", [](const Result& r) { return r.sink.num_rows(); })
      .def("__repr__", [](const Result& r) {
        return "<blockflow.Result " + r.diagram + ": " + std::to_string(r.sink.num_rows()) + " samples of " +
               std::to_string(r.sink.columns().size()) + " channels, " + r.stop_reason + ">";
      });

  py::class_<Diagram>(m, "Diagram", "A loaded, checked diagram (docs/python.md)")
      .def("run", &Diagram::Run, py::kw_only(), py::arg("t_end") = py::none(),
           py::arg("solver") = py::none(), py::arg("options") = py::none(), py::arg("out") = py::none(),
           py::arg("format") = "", py::arg("compiled") = false,
           "runs to t_end as `blockflow run --t-end T --set solver.type=S`; out= writes the log as --out "
           "does (.csv, .mat, .h5; format= as --format); compiled=True runs it compiled, as --compiled")
      .def_property_readonly("name", [](const Diagram& d) { return d.loaded().name; })
      .def_property_readonly("description", [](const Diagram& d) { return d.loaded().description; })
      .def_property_readonly("file", [](const Diagram& d) { return d.loaded().file; })
      .def_property_readonly("t_end", [](const Diagram& d) { return d.loaded().options.t_end; })
      .def_property_readonly("solver",
                             [](const Diagram& d) { return FindSolverOption("type")->get(d.loaded().options.solver); })
      .def_property_readonly("blocks", &Blocks, "the block ids, subsystems' as 'instance/block'")
      .def_property_readonly("ports", &Ports, "every output port ('block.port') and its width")
      .def_property_readonly("log", [](const Diagram& d) -> std::vector<std::string> {
        std::vector<std::string> names;
        const blockflow::Diagram& diagram = *d.loaded().diagram;
        for (const PortRef& p : d.loaded().log_signals)
          names.push_back(diagram.block(p.block).name() + "." + diagram.block(p.block).output(p.port).name);
        return names;
      }, "the logged ports")
      .def_property_readonly("warnings", [](const Diagram& d) -> std::vector<std::string> {
        std::vector<std::string> w;
        for (const Diagnostic& x : d.loaded().warnings) w.push_back(FormatDiagnostic(x));
        return w;
      })
      .def_property_readonly("yaml_text", [](const Diagram& d) { return d.source().text; })
      .def_property_readonly("overridden",
                             [](const Diagram& d) {
                               const LoadOptions& o = d.source().load;
                               return !o.sets.empty() || !o.overlay_files.empty() || o.t_end || !o.log.empty();
                             },
                             "whether set=, params=, t_end= or log= changed it from its file")
      .def("graph", &Graph, py::arg("out"), "writes the picture: .svg or .png (through Graphviz) or .dot")
      .def("dot", [](const Diagram& d) { return DiagramDot(d.loaded()); }, "the picture's DOT text")
      .def("__repr__", [](const Diagram& d) {
        return "<blockflow.Diagram " + d.loaded().name + " (" + d.loaded().file + "): " +
               std::to_string(d.loaded().diagram->num_blocks()) + " blocks>";
      });

  m.def(
      "_load",
      [](py::object path, py::object set, py::object params, std::optional<double> t_end, py::object log,
         bool allow_plugins, std::optional<std::string> text) {
        DiagramSource source;
        source.path = Path(path, "path");
        source.load.sets = SetTexts(set);
        source.load.overlay_files = Paths(params, "params");
        source.load.t_end = t_end;
        if (!log.is_none()) source.load.log = Paths(log, "log");
        source.load.allow_plugins = allow_plugins;
        if (text) source.text = *text;
        return Diagram(std::move(source));
      },
      py::arg("path"), py::arg("set") = py::none(), py::arg("params") = py::none(), py::arg("t_end") = py::none(),
      py::arg("log") = py::none(), py::arg("allow_plugins") = false, py::arg("text") = py::none());
}

}  // namespace blockflow::python
