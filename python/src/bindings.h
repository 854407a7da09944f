// What the pieces of the Python module (docs/python.md) share: the block
// registry it loads diagrams with, the translation of the engine's errors
// into the package's exceptions (python/blockflow/_errors.py), and Python
// values written as YAML.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/registry.h"

namespace blockflow::python {

namespace py = pybind11;

// The built-in block types and python_function (python_function.h).
const BlockRegistry& Registry();

// Registers the translators: InputError -> blockflow.DiagramError,
// SimulationError -> blockflow.SimulationError, WriteError ->
// blockflow.WriteError, Interrupted -> KeyboardInterrupt.
void RegisterErrorTranslators();
// A SimulationError as blockflow.SimulationError with `result` attached
// (None for none); returns the exception to throw.
py::error_already_set SimulationErrorWithResult(const class SimulationError& e, py::object result);
// Raises KeyboardInterrupt(what) with `result` attached: a run, sweep or
// tune that Ctrl-C stopped (engine_scope.h).
[[noreturn]] void RaiseInterrupted(const std::string& what, py::object result);

// A Python value as one YAML flow scalar or collection: numbers written so
// that they read back bit for bit (the shortest text that does), bools as
// true/false, None as null, str as a YAML string (quoted where YAML needs
// it), lists, tuples and NumPy arrays as sequences, dicts (str keys) as
// maps. Anything else is a TypeError naming `what`.
std::string ToYaml(py::handle value, const std::string& what, bool block_style = false);
// `set=` of load(): a dict {"ctrl.k": 4} or a list of "ctrl.k=4" texts, as
// the loader's "name=value" texts (LoadOptions::sets). A str value is YAML
// text as on the command line ("57 deg", "[1, 2]").
std::vector<std::string> SetTexts(py::handle set);
// A list of paths (str or os.PathLike), or one.
std::vector<std::string> Paths(py::handle paths, const std::string& what);
std::string Path(py::handle path, const std::string& what);

// Bindings, by file.
void BindDiagram(py::module_& m);   // diagram.cc: load, Diagram, Result
void BindStudies(py::module_& m);   // studies.cc: sweep, tune
void BindBlocks(py::module_& m);    // blocks.cc: blocks(), yaml, python_function names
void BindDiagramTests(py::module_& m);  // diagram_tests.cc: run_tests

}  // namespace blockflow::python
