// run_tests(): diagram tests (*.test.yaml, docs/format.md) from Python, as
// `blockflow test` runs them, for a pytest suite that keeps a project's
// diagram tests beside its Python ones (docs/python.md).
#include <pybind11/stl.h>

#include <sstream>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/study/test_runner.h"
#include "blockflow/python/src/bindings.h"
#include "blockflow/python/src/engine_scope.h"

namespace blockflow::python {

namespace {

py::dict ResultDict(const DiagramTestResult& r) {
  py::dict d;
  d["file"] = r.file;
  d["name"] = r.name;
  d["passed"] = r.passed();
  d["bad_input"] = r.bad_input();
  d["failure"] = r.failure;
  d["input_error"] = r.input_error;
  d["seconds"] = r.seconds;
  py::list expectations;
  for (const ExpectationResult& e : r.expectations) {
    py::dict x;
    x["kind"] = e.kind;
    x["signal"] = e.signal;
    x["passed"] = e.passed;
    x["bad_input"] = e.bad_input;
    x["measured"] = e.measured;
    x["bound"] = e.bound;
    x["file"] = e.loc.file;
    x["line"] = e.loc.line;
    x["column"] = e.loc.column;
    expectations.append(x);
  }
  d["expectations"] = expectations;
  return d;
}

py::dict RunTests(py::object paths, bool allow_plugins) {
  const std::vector<std::string> files = FindDiagramTests(Paths(paths, "paths"));
  if (files.empty())
    throw InputError(ErrorKind::kIncludeMissing, SourceLoc{}, "no *.test.yaml files found in the given paths");
  DiagramTestOptions options;
  options.load.allow_plugins = allow_plugins;
  std::ostringstream out, err;
  DiagramTestReport report;
  {
    EngineScope scope;
    report = RunDiagramTests(files, Registry(), options, out, err);
  }
  py::dict d;
  py::list results;
  for (const DiagramTestResult& r : report.results) results.append(ResultDict(r));
  d["results"] = results;
  d["files"] = report.files;
  d["exit_code"] = report.ExitCode();
  d["text"] = out.str();
  d["errors"] = err.str();
  d["interrupted"] = report.interrupted ? report.InterruptMessage() : std::string();
  return d;
}

}  // namespace

void BindDiagramTests(py::module_& m) {
  m.def("_run_tests", &RunTests, py::arg("paths"), py::arg("allow_plugins") = false);
}

}  // namespace blockflow::python
