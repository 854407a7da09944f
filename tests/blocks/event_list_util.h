// A run of a small YAML diagram that keeps its zero-crossing events, for
// the tests of blocks whose outputs switch or whose crossings must be
// located at a known time (min_max, relational_operator,
// compare_to_constant, logical_operator, quantizer, multiport_switch,
// coulomb_viscous_friction).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "block_test_util.h"

namespace blockflow::testing {

struct RecordedEvent {
  double t;
  std::string block;
  int function;
  int direction;
};

class EventList final : public EventSink {
 public:
  void Event(double t, const std::string& block, int function, int direction) override {
    events.push_back({t, block, function, direction});
  }
  // The times of `block`'s events.
  std::vector<double> TimesOf(const std::string& block) const {
    std::vector<double> t;
    for (const RecordedEvent& e : events)
      if (e.block == block) t.push_back(e.t);
    return t;
  }
  std::vector<RecordedEvent> events;
};

struct EventRun {
  std::unique_ptr<MemorySink> log = std::make_unique<MemorySink>();
  EventList events;
};

// Runs `yaml` into `run` (what it logged and its events stay in `run`
// when the run throws).
inline void SimulateWithEvents(const std::string& yaml, EventRun& run) {
  LoadedDiagram d = Load(yaml);
  Simulator sim(*d.diagram, d.options);
  sim.SetLog(d.log_signals, run.log.get());
  sim.SetEventLog(&run.events);
  sim.Run();
}

inline EventRun SimulateWithEvents(const std::string& yaml) {
  EventRun run;
  SimulateWithEvents(yaml, run);
  return run;
}

}  // namespace blockflow::testing
