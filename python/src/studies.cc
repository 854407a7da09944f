// sweep() and tune() (docs/python.md): the CLI's studies, from a file or
// from the YAML text of a dict, with the GIL released while they run (the
// engine's threads as on the command line). What they return is raw: the
// package wraps it (python/blockflow/_studies.py).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <tuple>

#include "blockflow/engine/files.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/study/study.h"
#include "blockflow/engine/study/sweep.h"
#include "blockflow/engine/study/tune.h"
#include "blockflow/python/src/bindings.h"
#include "blockflow/python/src/engine_scope.h"

namespace blockflow::python {

namespace {

// A runs x columns array, copied row by row.
template <typename Row>
py::array_t<double> Matrix(size_t rows, size_t cols, const Row& row) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
  auto m = a.mutable_unchecked<2>();
  for (size_t i = 0; i < rows; ++i) {
    const std::vector<double>& r = row(i);
    for (size_t j = 0; j < cols; ++j) m(i, j) = j < r.size() ? r[j] : std::nan("");
  }
  return a;
}

py::dict SweepDict(const SweepOutcome& o) {
  py::dict d;
  d["parameters"] = o.parameter_columns;
  d["metrics"] = o.metric_names;
  const size_t n = o.runs.size();
  py::array_t<long long> index(static_cast<py::ssize_t>(n)), seed(static_cast<py::ssize_t>(n));
  py::array_t<bool> ok(static_cast<py::ssize_t>(n));
  py::list failures;
  for (size_t i = 0; i < n; ++i) {
    index.mutable_at(i) = static_cast<long long>(o.runs[i].index);
    seed.mutable_at(i) = o.runs[i].seed;
    ok.mutable_at(i) = o.runs[i].outcome.ok;
    failures.append(o.runs[i].outcome.failure);
  }
  d["index"] = index;
  d["seed"] = seed;
  d["ok"] = ok;
  d["failure"] = failures;
  d["values"] = Matrix(n, o.parameter_columns.size(), [&](size_t i) -> const std::vector<double>& { return o.runs[i].values; });
  static const std::vector<double> none;
  d["metric_values"] = Matrix(n, o.metric_names.size(), [&](size_t i) -> const std::vector<double>& {
    return o.runs[i].outcome.ok ? o.runs[i].outcome.values : none;
  });
  d["planned"] = o.planned;
  d["interrupted"] = o.interrupted ? SignalName(o.interrupted) : std::string();
  d["seconds"] = o.seconds;
  d["save_failure"] = o.save_failure;
  return d;
}

py::dict TuneDict(const TuneSpec& spec, const TuneOutcome& o) {
  py::dict d;
  std::vector<std::string> names;
  std::vector<std::pair<double, double>> bounds;
  for (const TuneParameter& p : spec.parameters) {
    names.push_back(p.name);
    bounds.emplace_back(p.lower, p.upper);
  }
  d["parameters"] = names;
  d["bounds"] = bounds;
  d["initial"] = o.initial;
  d["best"] = o.kept_own_values ? o.initial : o.abc.best;
  d["best_cost"] = o.best_cost();
  d["before"] = o.before;
  d["kept_own_values"] = o.kept_own_values;
  d["evaluations"] = o.abc.evaluations;
  d["failed_runs"] = o.failed_runs;
  py::array_t<double> history({static_cast<py::ssize_t>(o.abc.history.size()), static_cast<py::ssize_t>(4)});
  auto h = history.mutable_unchecked<2>();
  for (size_t i = 0; i < o.abc.history.size(); ++i) {
    const AbcCycle& c = o.abc.history[i];
    h(i, 0) = c.cycle;
    h(i, 1) = c.best;
    h(i, 2) = c.mean;
    h(i, 3) = static_cast<double>(c.evaluations);
  }
  d["history"] = history;
  d["seconds"] = o.seconds;
  d["threads"] = o.threads;
  d["interrupted"] = o.interrupted ? SignalName(o.interrupted) : std::string();
  d["warnings"] = o.warnings;
  d["nothing_found"] = o.nothing_found();
  return d;
}

template <typename Spec>
Spec LoadSpec(py::object path, std::optional<std::string> text, Spec (*from_file)(const std::string&),
              Spec (*from_text)(const std::string&, const std::string&), bool allow_plugins) {
  Spec spec;
  if (text) {
    // A dict's problems are cited in "<dict>"; the files it writes are
    // named by `path` (the package gives "NAME.tune.yaml" from its name).
    const std::string label = "<dict>";
    {
      py::gil_scoped_release release;
      spec = from_text(*text, label);
    }
    if (!path.is_none()) spec.base.file = Path(path, "spec");
  } else {
    const std::string file = Path(path, "spec");
    py::gil_scoped_release release;
    spec = from_file(file);
  }
  spec.base.load.allow_plugins = allow_plugins;
  return spec;
}

py::object Sweep(py::object path, std::optional<std::string> text, int threads, std::optional<std::string> runs,
                 std::optional<std::string> out, std::optional<std::string> save_runs, const std::string& format,
                 bool progress, bool allow_plugins) {
  const SweepSpec spec = LoadSpec<SweepSpec>(path, text, &LoadSweepSpec, &LoadSweepSpecFromString, allow_plugins);
  size_t begin = 0, end = spec.runs;
  if (runs) std::tie(begin, end) = ParseRunRange(*runs, spec.runs);
  if (out) RefuseToOverwriteInput(*out, StudyInputs(spec.base));
  // As `blockflow sweep`: a spec's `save_runs: true` saves them beside the summary.
  if (!save_runs && spec.save_runs && out) {
    const std::filesystem::path summary(*out);
    save_runs = (summary.parent_path() / summary.stem()).string() + ".runs";
  }
  // As `blockflow sweep --out OUT --format F`: the summary's format by its
  // extension, the saved runs' by F; checked before the runs.
  const SweepFormats formats = CheckSweepFormats(out.value_or("summary.csv"), format);
  SweepOutcome outcome;
  {
    EngineScope scope;
    outcome = RunSweep(spec, Registry(), threads, begin, end, progress, save_runs.value_or(""), formats.runs);
    if (out) WriteSweepSummary(outcome, *out, formats.summary);
  }
  py::dict d = SweepDict(outcome);
  if (outcome.interrupted) RaiseInterrupted("sweep interrupted by " + SignalName(outcome.interrupted), d);
  return d;
}

py::object Tune(py::object path, std::optional<std::string> text, int threads, bool progress,
                std::optional<std::string> out_dir, bool allow_plugins) {
  const TuneSpec spec = LoadSpec<TuneSpec>(path, text, &LoadTuneSpec, &LoadTuneSpecFromString, allow_plugins);
  if (out_dir) RefuseToOverwriteTuneInputs(spec, *out_dir);
  TuneOutcome outcome;
  std::vector<std::string> written;
  {
    EngineScope scope;
    outcome = RunTune(spec, Registry(), threads, progress);
    if (out_dir && !outcome.nothing_found()) written = WriteTuneOutputs(spec, outcome, Registry(), *out_dir);
  }
  py::dict d = TuneDict(spec, outcome);
  d["written"] = written;
  if (outcome.interrupted) RaiseInterrupted("tune interrupted by " + SignalName(outcome.interrupted), d);
  return d;
}

}  // namespace

void BindStudies(py::module_& m) {
  m.def("_sweep", &Sweep, py::arg("path"), py::arg("text"), py::arg("threads"), py::arg("runs"), py::arg("out"),
        py::arg("save_runs"), py::arg("format"), py::arg("progress"), py::arg("allow_plugins"));
  m.def("_tune", &Tune, py::arg("path"), py::arg("text"), py::arg("threads"), py::arg("progress"),
        py::arg("out_dir"), py::arg("allow_plugins"));
}

}  // namespace blockflow::python
