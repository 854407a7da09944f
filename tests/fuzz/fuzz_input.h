// One input of the loader fuzzer, shared by the libFuzzer target and the
// regression test of the normal build, so that a case found by fuzzing is
// replayed exactly as it was found.
//
// The text is loaded as "fuzz.yaml" (subsystem files are looked up from the
// working directory). Bad input must end in an InputError; a diagram that
// loads is simulated briefly, and a failing run must end in a
// SimulationError. Anything else escapes, which the fuzzer reports as a
// crash. The run is bounded so that one input stays fast: t_end at most
// kMaxTime, at most kMaxMajorSteps major steps and kMaxSolverSteps solver
// steps between two of them, and only small diagrams are simulated at all.
#pragma once

#include <string>

#include "blockflow/engine/registry.h"

namespace blockflow::fuzz {

constexpr double kMaxTime = 0.1;
constexpr long kMaxMajorSteps = 200;
constexpr long kMaxSolverSteps = 200;
constexpr int kMaxSimulatedBlocks = 200;
constexpr int kMaxSimulatedStates = 64;

enum class Outcome { kInputError, kSimulated, kSimulationError, kNotSimulated };

// Loads `text` and, when it loads, runs it briefly. Throws whatever the
// engine throws other than InputError and SimulationError.
Outcome LoadAndRun(const std::string& text, const BlockRegistry& registry);

}  // namespace blockflow::fuzz
