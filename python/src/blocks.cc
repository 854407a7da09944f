// blocks(): every block type's descriptor as dicts; the callables of
// python_function blocks; Python values as YAML for the package's Builder
// and study dicts (docs/python.md).
#include <pybind11/stl.h>

#include "blockflow/engine/descriptor.h"
#include "blockflow/python/src/bindings.h"
#include "blockflow/python/src/python_function.h"
#include "blockflow/solvers/solver_options.h"

namespace blockflow::python {

namespace {

const char* TypeName(ParamType t) {
  switch (t) {
    case ParamType::kReal: return "real";
    case ParamType::kChannels: return "channels";
    case ParamType::kVector: return "vector";
    case ParamType::kMatrix: return "matrix";
    case ParamType::kInt: return "int";
    case ParamType::kChoice: return "choice";
    case ParamType::kBool: return "bool";
    case ParamType::kSampleTime: return "sample_time";
    case ParamType::kTable: return "table";
    case ParamType::kString: return "string";
  }
  return "?";
}

py::list PortDicts(const std::vector<PortSpec>& ports) {
  py::list list;
  for (const PortSpec& p : ports) {
    py::dict d;
    d["name"] = p.name;
    d["width"] = p.width;
    d["optional"] = p.optional;
    d["doc"] = p.doc;
    list.append(d);
  }
  return list;
}

py::dict DescriptorDict(const BlockType& type) {
  const BlockDescriptor& desc = type.descriptor;
  py::dict d;
  d["type"] = desc.type;
  d["summary"] = desc.summary;
  d["equations"] = desc.equations;
  d["plugin"] = type.plugin;
  py::list params;
  for (const ParamSpec& p : desc.params) {
    py::dict pd;
    pd["name"] = p.name;
    pd["type"] = TypeName(p.type);
    pd["unit"] = p.unit;
    pd["default"] = p.default_value.empty() ? py::object(py::none()) : py::object(py::str(p.default_value));
    pd["required"] = p.required;
    pd["constraint"] = p.constraint.ToString();
    pd["choices"] = p.choices;
    pd["doc"] = p.doc;
    params.append(pd);
  }
  d["parameters"] = params;
  d["inputs"] = PortDicts(desc.inputs);
  d["outputs"] = PortDicts(desc.outputs);
  return d;
}

}  // namespace

void BindBlocks(py::module_& m) {
  m.def(
      "blocks",
      [] {
        py::list list;
        for (const std::string& name : Registry().TypeNames()) list.append(DescriptorDict(*Registry().Find(name)));
        return list;
      },
      "every block type's descriptor: type, summary, equations, parameters (name, type, unit, default, "
      "required, constraint, choices, doc), inputs and outputs (name, width, optional, doc)");
  m.def(
      "solvers",
      [] {
        py::list list;
        for (const SolverDescription& s : SolverDescriptions()) {
          py::dict d;
          d["name"] = s.name;
          d["step"] = s.step;
          d["kind"] = s.kind;
          d["method"] = s.method;
          d["library"] = s.library;
          list.append(d);
        }
        return list;
      },
      "the solvers a diagram's solver.type names");
  m.def(
      "register_function",
      [](const std::string& name, py::object f) {
        if (!PyCallable_Check(f.ptr())) throw py::type_error("register_function: '" + name + "' is not callable");
        if (name.empty()) throw py::value_error("register_function: the name is empty");
        RegisterFunction(name, f.ptr());
      },
      py::arg("name"), py::arg("function"),
      "makes `function(t, u)` the one python_function blocks name by `function: NAME`");
  m.def("unregister_function", &UnregisterFunction, py::arg("name"));
  m.def("registered_functions", &FunctionNames);
  m.def("_to_yaml", [](py::object value, bool block_style) { return ToYaml(value, "value", block_style); },
        py::arg("value"), py::arg("block_style") = false);
}

}  // namespace blockflow::python
