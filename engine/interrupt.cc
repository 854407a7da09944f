#include "engine/interrupt.h"

#include <atomic>
#include <csignal>
#include <sstream>

namespace blockflow {

namespace {

// A lock-free atomic is safe to write from a signal handler, and to read
// from every worker thread.
std::atomic<int> pending{0};
static_assert(std::atomic<int>::is_always_lock_free);

// How many InterruptibleScopes are open.
std::atomic<int> interruptible{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void OnSignal(int signal) {
  // The next one of the same kind ends the program, as usual.
  std::signal(signal, SIG_DFL);
  // Nothing is running that would look at the record: end now (signal and
  // raise are async-signal-safe).
  if (interruptible.load(std::memory_order_relaxed) == 0) {
    std::raise(signal);
    return;
  }
  pending.store(signal, std::memory_order_relaxed);
}

}  // namespace

void InstallInterruptHandlers() {
  struct sigaction action = {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

InterruptibleScope::InterruptibleScope() { interruptible.fetch_add(1, std::memory_order_relaxed); }
InterruptibleScope::~InterruptibleScope() { interruptible.fetch_sub(1, std::memory_order_relaxed); }

void RequestInterrupt(int signal) { pending.store(signal, std::memory_order_relaxed); }

int InterruptSignal() { return pending.load(std::memory_order_relaxed); }

void ClearInterrupt() { pending.store(0, std::memory_order_relaxed); }

std::string SignalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

namespace {
std::string Describe(double time, int signal) {
  std::ostringstream os;
  os.precision(10);
  os << "interrupted by " << SignalName(signal) << " at t = " << time << " s";
  return os.str();
}
}  // namespace

Interrupted::Interrupted(double time, int signal)
    : std::runtime_error(Describe(time, signal)), time_(time), signal_(signal) {}

}  // namespace blockflow
