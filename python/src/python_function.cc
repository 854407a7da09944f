#include "blockflow/python/src/python_function.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace blockflow::python {

namespace py = pybind11;

namespace {

// name -> strong reference; only touched with the GIL held. The references
// are never released at exit (the interpreter may be gone by then).
std::map<std::string, PyObject*>& Functions() {
  static auto* functions = new std::map<std::string, PyObject*>();
  return *functions;
}

const ParamSpec kFunction{.name = "function",
                          .type = ParamType::kString,
                          .required = true,
                          .doc = "the name of a callable given to blockflow.register_function"};
const ParamSpec kOutputWidth{.name = "output_width",
                             .type = ParamType::kInt,
                             .default_value = "1",
                             .constraint = Constraint::Range(1, 1 << 20),
                             .doc = "the number of values the callable returns"};

std::string Known() {
  std::string text;
  for (const auto& [name, f] : Functions()) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none is registered" : "registered: " + text;
}

}  // namespace

void RegisterFunction(const std::string& name, PyObject* callable) {
  Py_INCREF(callable);
  auto [it, inserted] = Functions().try_emplace(name, callable);
  if (!inserted) {
    Py_DECREF(it->second);
    it->second = callable;
  }
}

bool UnregisterFunction(const std::string& name) {
  auto it = Functions().find(name);
  if (it == Functions().end()) return false;
  Py_DECREF(it->second);
  Functions().erase(it);
  return true;
}

std::vector<std::string> FunctionNames() {
  std::vector<std::string> names;
  for (const auto& [name, f] : Functions()) names.push_back(name);
  return names;
}

PythonFunction::PythonFunction(std::string name, std::string function, int width, int output_width,
                               SampleTime sample_time)
    : Block(std::move(name), "python_function"), function_(std::move(function)), width_(width),
      output_width_(output_width) {
  CheckedParameter(kOutputWidth, {static_cast<double>(output_width)});
  if (!sample_time.is_discrete())
    FailParameter("sample_time", ErrorKind::kSampleTime,
                  "a python_function runs at a sample period > 0 (it is called at its hits only)");
  {
    py::gil_scoped_acquire gil;
    auto it = Functions().find(function_);
    if (it == Functions().end())
      FailParameter(kFunction, ErrorKind::kBadValue,
                    "no Python function '" + function_ + "' (" + Known() +
                        "; register one with blockflow.register_function)");
    callable_ = it->second;
    Py_INCREF(callable_);
  }
  const int u = DeclareInputPort("u", width);
  DeclareOutputPort("y", output_width, {u});
  DeclareSampleTime(sample_time);
}

PythonFunction::~PythonFunction() {
  if (callable_ && Py_IsInitialized()) {
    py::gil_scoped_acquire gil;
    Py_DECREF(callable_);
  }
}

BlockDescriptor PythonFunction::Describe() {
  BlockDescriptor d;
  d.type = "python_function";
  d.summary = "Output computed by a Python callable, at a sample time (Python module only; slow)";
  d.equations = "y[k] = f(t_k, u[k]) at the hits of sample_time; f a registered Python callable";
  d.width_rule = WidthRule::kFromInput;
  ParamSpec st = SampleTimeParam("", "the period in s at which f is called, or [period, offset]");
  st.required = true;
  d.params = {kFunction, kOutputWidth, st};
  d.inputs = {{.name = "u", .width = "width", .doc = "f's second argument, a copy"}};
  d.outputs = {{.name = "y", .width = "output_width", .doc = "what f returns"}};
  return d;
}

std::unique_ptr<Block> PythonFunction::Make(const BlockArgs& args) {
  return std::make_unique<PythonFunction>(args.id(), args.String(kFunction.name), args.width(),
                                          args.Int(kOutputWidth.name), args.sample_time());
}

void PythonFunction::CalcOutput(const BlockContext& c, int, double* y) const {
  py::gil_scoped_acquire gil;
  std::string problem;
  try {
    py::array_t<double> u(width_);
    std::copy(c.input(0), c.input(0) + width_, u.mutable_data());
    py::object r = py::reinterpret_borrow<py::object>(callable_)(c.time(), u);
    auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(r);
    if (!values) {
      PyErr_Clear();
      problem = "returned a " + py::str(r.get_type().attr("__name__")).cast<std::string>() + ", not numbers";
    } else if (values.size() != output_width_) {
      problem = "returned " + std::to_string(values.size()) + " values, expected output_width = " +
                std::to_string(output_width_);
    } else {
      std::copy(values.data(), values.data() + output_width_, y);
      for (int i = 0; i < output_width_; ++i)
        if (!std::isfinite(y[i])) problem = "returned " + std::to_string(y[i]) + " (not finite) at index " + std::to_string(i);
    }
  } catch (py::error_already_set& e) {
    problem = std::string("raised ") + e.what();
  }
  if (!problem.empty()) throw std::runtime_error("the Python function '" + function_ + "' " + problem);
}

}  // namespace blockflow::python
