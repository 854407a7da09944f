// Stopping a run cleanly on Ctrl-C (SIGINT) or SIGTERM.
//
// The handlers only record the signal. The scheduler looks at the record
// once per major step, after the row of that step is logged: it finishes
// the log with a "# stopped: interrupted by SIGINT at t = ... s" line and
// throws Interrupted. Batches stop handing out runs, keep every finished
// one, and the program exits with 128 + the signal (130 for SIGINT, 143
// for SIGTERM). A second signal of the same kind ends the program at once
// (the handler restores the default action after the first).
#pragma once

#include <stdexcept>
#include <string>

namespace blockflow {

// Installs the handlers of SIGINT and SIGTERM (the program does, once).
// A signal is only recorded while an InterruptibleScope is open (a run, a
// batch, a search, a test file): there it is honoured at the next major
// step. Anywhere else (loading a file, writing one) nothing would look at
// the record, so the signal ends the program at once, as it would without
// a handler.
void InstallInterruptHandlers();

// While one lives, SIGINT and SIGTERM are recorded for the scheduler to
// honour (see above). Scopes nest and may live on several threads.
class InterruptibleScope {
 public:
  InterruptibleScope();
  ~InterruptibleScope();
  InterruptibleScope(const InterruptibleScope&) = delete;
  InterruptibleScope& operator=(const InterruptibleScope&) = delete;
};

// Records a request to stop, as the handlers do; tests call it directly.
void RequestInterrupt(int signal);
// The signal of the pending request, or 0. Cheap: one atomic load.
int InterruptSignal();
// Forgets a pending request.
void ClearInterrupt();

// "SIGINT", "SIGTERM", or "signal N".
std::string SignalName(int signal);
// The exit code of a program stopped by `signal`: 128 + signal.
inline int InterruptExitCode(int signal) { return 128 + signal; }

// A run stopped by a request at simulated time `time()`.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(double time, int signal);
  double time() const { return time_; }
  int signal() const { return signal_; }

 private:
  double time_;
  int signal_;
};

}  // namespace blockflow
