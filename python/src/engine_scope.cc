#include "blockflow/python/src/engine_scope.h"

namespace blockflow::python {

namespace {

void OnSigint(int signal) { RequestInterrupt(signal); }

bool OnMainThread() {
  namespace py = pybind11;
  py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

}  // namespace

EngineScope::EngineScope() {
  ClearInterrupt();
  if (OnMainThread()) {
    struct sigaction action {};
    action.sa_handler = &OnSigint;
    sigemptyset(&action.sa_mask);
    handler_installed_ = sigaction(SIGINT, &action, &previous_) == 0;
  }
  release_.emplace();
}

EngineScope::~EngineScope() {
  release_.reset();
  if (handler_installed_) sigaction(SIGINT, &previous_, nullptr);
  ClearInterrupt();
}

}  // namespace blockflow::python
