// The extension module blockflow._blockflow (docs/python.md): the registry,
// the engine's errors as the package's exceptions, Python values as YAML.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/simulator.h"
#include "blockflow/python/src/bindings.h"
#include "blockflow/python/src/python_function.h"

namespace blockflow::python {

const BlockRegistry& Registry() {
  static const BlockRegistry registry = [] {
    BlockRegistry r = BuiltinBlockRegistry();
    r.Register(PythonFunction::Describe(), &PythonFunction::Make);
    return r;
  }();
  return registry;
}

namespace {

py::object ErrorClass(const char* name) { return py::module_::import("blockflow._errors").attr(name); }

[[noreturn]] void Raise(py::object cls, py::object exc) {
  PyErr_SetObject(cls.ptr(), exc.ptr());
  throw py::error_already_set();
}

py::object Problems(const InputError& e) {
  py::object problem = ErrorClass("Problem");
  py::list list;
  for (const Diagnostic& d : e.diagnostics())
    list.append(problem(std::string(ErrorKindName(d.kind)), d.loc.file, d.loc.line, d.loc.column, d.message,
                        FormatDiagnostic(d)));
  return list;
}

}  // namespace

py::error_already_set SimulationErrorWithResult(const SimulationError& e, py::object result) {
  py::object cls = ErrorClass("SimulationError");
  py::object exc = cls(std::string(e.what()), e.time(), e.block(), e.reason(), result);
  PyErr_SetObject(cls.ptr(), exc.ptr());
  return py::error_already_set();
}

void RaiseInterrupted(const std::string& what, py::object result) {
  py::object exc = py::module_::import("builtins").attr("KeyboardInterrupt")(what);
  exc.attr("result") = result;
  PyErr_SetObject(PyExc_KeyboardInterrupt, exc.ptr());
  throw py::error_already_set();
}

void RegisterErrorTranslators() {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object cls = ErrorClass("DiagramError");
      Raise(cls, cls(std::string(e.what()), Problems(e)));
    } catch (const SimulationError& e) {
      throw SimulationErrorWithResult(e, py::none());
    } catch (const WriteError& e) {
      py::object cls = ErrorClass("WriteError");
      Raise(cls, cls(std::string(e.what()), e.path()));
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
}

// ---------------------------------------------------------------------------
// Python values as YAML.

namespace {

std::string NumberText(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // the shortest text that reads back
  std::string text(buf, end);
  // "1e+20" reads back as a number in YAML only with a dot or without the
  // sign's ambiguity; yaml-cpp's readers and ours take both.
  return text;
}

// Deeper than a diagram, a study or a value ever nests: a list that holds
// itself would otherwise recurse until the stack ran out.
constexpr int kMaxDepth = 64;

YAML::Node ToNode(py::handle value, const std::string& what, int depth = 0) {
  if (depth > kMaxDepth)
    throw py::value_error(what + ": nested more than " + std::to_string(kMaxDepth) +
                          " levels deep (a list or dict that holds itself?)");
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value)) return YAML::Node(py::str(value).cast<std::string>());
  if (py::isinstance<py::float_>(value)) return YAML::Node(NumberText(value.cast<double>()));
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::array>(value)) return ToNode(value.attr("tolist")(), what, depth + 1);
  // NumPy scalars (numpy.float64 is a float already; numpy.int64 is not an int).
  if (py::hasattr(value, "dtype") && py::hasattr(value, "item")) return ToNode(value.attr("item")(), what, depth + 1);
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (auto [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error(what + ": a key is " + py::repr(k).cast<std::string>() + ", not a str");
      const std::string key = k.cast<std::string>();
      map[key] = ToNode(v, what + "." + key, depth + 1);
    }
    return map;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (py::handle item : value) seq.push_back(ToNode(item, what, depth + 1));
    return seq;
  }
  throw py::type_error(what + ": cannot write a " +
                       py::str(value.get_type().attr("__name__")).cast<std::string>() +
                       " as a diagram value (numbers, str, bool, lists, NumPy arrays and dicts can)");
}

// The top two levels in block style (a diagram's keys, its blocks: and
// connections:), everything deeper in flow style (a block's parameters,
// every list), as the shipped diagrams are written.
void SetStyles(YAML::Node node, int depth) {
  if (!node.IsMap() && !node.IsSequence()) return;
  if (depth >= 2) {
    node.SetStyle(YAML::EmitterStyle::Flow);
    return;
  }
  if (node.IsMap())
    for (auto it = node.begin(); it != node.end(); ++it) SetStyles(it->second, depth + 1);
  else
    for (auto item : node) SetStyles(item, depth + 1);
}

}  // namespace

std::string ToYaml(py::handle value, const std::string& what, bool block_style) {
  YAML::Node node = ToNode(value, what);
  if (block_style) {
    SetStyles(node, 0);
  } else {
    node.SetStyle(YAML::EmitterStyle::Flow);
  }
  YAML::Emitter out;
  out << node;
  if (!out.good()) throw py::value_error(what + ": cannot be written as YAML: " + out.GetLastError());
  return out.c_str();
}

std::vector<std::string> SetTexts(py::handle set) {
  std::vector<std::string> texts;
  if (set.is_none()) return texts;
  if (py::isinstance<py::dict>(set)) {
    for (auto [k, v] : set.cast<py::dict>()) {
      const std::string name = py::str(k).cast<std::string>();
      texts.push_back(name + "=" + (py::isinstance<py::str>(v) ? v.cast<std::string>() : ToYaml(v, name)));
    }
    return texts;
  }
  if (py::isinstance<py::str>(set)) return {set.cast<std::string>()};
  for (py::handle item : set) {
    if (!py::isinstance<py::str>(item)) throw py::type_error("set: a list holds \"name=value\" texts");
    texts.push_back(item.cast<std::string>());
  }
  return texts;
}

std::string Path(py::handle path, const std::string& what) {
  py::object text = py::module_::import("os").attr("fspath")(path);
  if (!py::isinstance<py::str>(text)) throw py::type_error(what + ": a path is a str or os.PathLike");
  return text.cast<std::string>();
}

std::vector<std::string> Paths(py::handle paths, const std::string& what) {
  std::vector<std::string> out;
  if (paths.is_none()) return out;
  if (py::isinstance<py::str>(paths) || py::hasattr(paths, "__fspath__")) return {Path(paths, what)};
  for (py::handle p : paths) out.push_back(Path(p, what));
  return out;
}

}  // namespace blockflow::python

PYBIND11_MODULE(_blockflow, m) {
  namespace bp = blockflow::python;
  m.doc() = "The blockflow engine (docs/python.md); use the package blockflow.";
  m.attr("__version__") = BLOCKFLOW_VERSION;
  bp::RegisterErrorTranslators();
  bp::BindDiagram(m);
  bp::BindStudies(m);
  bp::BindBlocks(m);
  bp::BindDiagramTests(m);
}
