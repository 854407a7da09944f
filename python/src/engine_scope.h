// While the engine runs from Python (docs/python.md): the GIL is released,
// so that other Python threads run and the engine's threads never wait for
// it, and Ctrl-C (SIGINT) asks the engine to stop at its next major step,
// as on the command line (engine/interrupt.h): the run ends with the rows
// up to there, and the call raises KeyboardInterrupt. Python's own handler
// is restored afterwards. Only on Python's main thread, where signals
// arrive; elsewhere only the GIL is released.
#pragma once

#include <pybind11/pybind11.h>

#include <csignal>
#include <optional>

#include "blockflow/engine/interrupt.h"

namespace blockflow::python {

class EngineScope {
 public:
  EngineScope();
  ~EngineScope();
  EngineScope(const EngineScope&) = delete;
  EngineScope& operator=(const EngineScope&) = delete;

 private:
  bool handler_installed_ = false;
  struct sigaction previous_ {};
  InterruptibleScope interruptible_;
  std::optional<pybind11::gil_scoped_release> release_;
};

}  // namespace blockflow::python
