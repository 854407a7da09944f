// The artificial bee colony (Karaboga 2005; Karaboga and Basturk 2007),
// minimising a cost over a box.
//
// The colony has SN = colony_size / 2 food sources (candidate solutions).
// Each cycle:
//   - employed bees: for every source i, a neighbour v = x_i with one
//     coordinate j moved, v_j = x_ij + phi (x_ij - x_kj), phi ~ U[-1, 1],
//     k != i a random source, clipped to the bounds; greedy selection keeps
//     the better of x_i and v, and counts a trial when x_i stays;
//   - onlooker bees: SN onlookers each pick a source with probability
//     fit_i / sum(fit), fit = 1 / (1 + cost) (1 + |cost| for a negative
//     cost), and search its neighbourhood the same way;
//   - scout: the source whose trials exceed `limit` (the one with the most)
//     is abandoned and replaced by a uniform random point.
// The best point ever evaluated is kept. With `initial`, the first source
// starts there (for a tuner: the diagram's own values).
//
// Parallel evaluation: the candidates of one phase are drawn first (every
// random number from one seeded stream, in a fixed order), evaluated as a
// batch, then selected in order. For employed bees this is Karaboga's
// algorithm exactly; onlookers choose their sources from the fitness at the
// start of their phase (a synchronous onlooker phase), so that the result
// does not depend on how many threads evaluate a batch. A cost that is not
// finite (a run that failed) is infinite: it is never kept over a finite one.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace blockflow {

struct AbcOptions {
  int colony_size = 20;   // employed + onlooker bees; SN = colony_size / 2 sources
  int limit = 0;          // trials before a source is abandoned; 0: SN * dimensions
  int max_cycles = 50;
  long max_evaluations = 0;  // 0: no budget beyond max_cycles
  std::uint32_t seed = 1;
  // When given, the first food source starts here (clipped to the bounds)
  // instead of at a random point, so that the result is never worse than
  // it; the other sources start at random.
  std::vector<double> initial;

  void Validate(int dimensions) const;  // throws std::invalid_argument
};

struct AbcCycle {
  int cycle = 0;           // 0: the initial colony
  double best = 0.0;       // best cost so far
  double mean = 0.0;       // mean finite cost of the current sources
  long evaluations = 0;    // so far
};

struct AbcResult {
  std::vector<double> best;
  double best_cost = 0.0;
  long evaluations = 0;
  std::vector<AbcCycle> history;
};

// Costs of a batch of points (one per point, same order).
using BatchCost = std::function<std::vector<double>(const std::vector<std::vector<double>>&)>;

// Minimises `cost` over [lower, upper]. `on_cycle`, if given, sees each
// history row as it is made.
AbcResult MinimizeAbc(const std::vector<double>& lower, const std::vector<double>& upper,
                      const BatchCost& cost, const AbcOptions& options,
                      const std::function<void(const AbcCycle&)>& on_cycle = nullptr);

}  // namespace blockflow
