// python_function: a block whose output is a Python callable's
// (docs/python.md), for prototyping a law in Python before writing it in
// C++. Only the Python module's registry has it; the command line does
// not run Python code, so a diagram that uses it loads only from Python.
//
//   u (width)  ->  y (output_width), direct feedthrough
//
//   y[k] = f(t_k, u[k])     at the hits t_k of `sample_time` (discrete, > 0)
//
// `function` names a callable registered with
// blockflow.register_function(name, f) (a Builder registers one given
// directly). f receives t (a float) and u (a new 1-D float64 array of the
// input, a copy) and returns a number or a sequence of output_width
// numbers. Slow by design: every call takes the GIL and makes Python
// objects (a few microseconds; so a major step of a diagram with it
// allocates, unlike every other block's). An exception in f, or a result
// of the wrong size or not finite, stops the run with a SimulationError at
// that time in this block, the Python error's text in its message.
#pragma once

#include <string>

#include "blockflow/engine/block.h"
#include "blockflow/engine/descriptor.h"

struct _object;

namespace blockflow::python {

class PythonFunction final : public Block {
 public:
  // Looks the callable up by name (takes the GIL). Throws ParameterError
  // for an unknown name.
  PythonFunction(std::string name, std::string function, int width, int output_width,
                 SampleTime sample_time);
  ~PythonFunction() override;

  static BlockDescriptor Describe();
  static std::unique_ptr<Block> Make(const BlockArgs& args);

  void CalcOutput(const BlockContext& c, int port, double* y) const override;

 private:
  std::string function_;
  _object* callable_ = nullptr;  // a strong reference
  int width_, output_width_;
};

// The callables python_function blocks name (with the GIL held).
void RegisterFunction(const std::string& name, _object* callable);
bool UnregisterFunction(const std::string& name);
std::vector<std::string> FunctionNames();

}  // namespace blockflow::python
