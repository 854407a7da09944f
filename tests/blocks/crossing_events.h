// Runs a diagram with its zero-crossing events recorded, for the tests of
// blocks whose crossings must be located at a known time.
#pragma once

#include <string>
#include <vector>

#include "block_test_util.h"

namespace blockflow::testing {

struct CrossingEvent {
  double t;
  std::string block;
  int function;
  int direction;
};

class CrossingEvents final : public EventSink {
 public:
  void Event(double t, const std::string& block, int function, int direction) override {
    events.push_back({t, block, function, direction});
  }
  std::vector<CrossingEvent> events;
};

struct EventRun {
  MemorySink log;
  CrossingEvents crossings;
};

inline void SimulateWithEvents(const std::string& yaml, EventRun& run) {
  LoadedDiagram d = Load(yaml);
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, &run.log);
  sim.SetEventLog(&run.crossings);
  sim.Run();
}

}  // namespace blockflow::testing
