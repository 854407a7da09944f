#include "blockflow/engine/study/abc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "blockflow/engine/random.h"

namespace blockflow {

void AbcOptions::Validate(int dimensions) const {
  if (dimensions < 1) throw std::invalid_argument("ABC needs at least one parameter to tune");
  if (colony_size < 4 || colony_size % 2 != 0)
    throw std::invalid_argument("ABC colony_size must be an even number >= 4");
  if (limit < 0) throw std::invalid_argument("ABC limit must be >= 0 (0: SN * dimensions)");
  if (max_cycles < 0) throw std::invalid_argument("ABC max_cycles must be >= 0");
  if (max_evaluations < 0) throw std::invalid_argument("ABC max_evaluations must be >= 0");
  if (!initial.empty() && static_cast<int>(initial.size()) != dimensions)
    throw std::invalid_argument("ABC initial point has the wrong number of values");
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Fitness(double cost) {
  if (!std::isfinite(cost)) return 0.0;
  return cost >= 0 ? 1.0 / (1.0 + cost) : 1.0 + std::fabs(cost);
}

class Colony {
 public:
  Colony(const std::vector<double>& lower, const std::vector<double>& upper, const BatchCost& cost,
         const AbcOptions& options)
      : lower_(lower), upper_(upper), cost_(cost), options_(options), random_(options.seed),
        dims_(static_cast<int>(lower.size())), sources_(options.colony_size / 2),
        limit_(options.limit > 0 ? options.limit : sources_ * dims_) {}

  AbcResult Run(const std::function<void(const AbcCycle&)>& on_cycle) {
    x_.resize(sources_);
    for (auto& xi : x_) xi = RandomPoint();
    if (!options_.initial.empty()) {
      for (int j = 0; j < dims_; ++j) x_[0][j] = std::clamp(options_.initial[j], lower_[j], upper_[j]);
    }
    cost_of_ = Evaluate(x_);
    trials_.assign(sources_, 0);
    Record(0, on_cycle);
    for (int cycle = 1; cycle <= options_.max_cycles && !OverBudget(); ++cycle) {
      // Employed bees: one neighbour per source.
      std::vector<int> who(sources_);
      for (int i = 0; i < sources_; ++i) who[i] = i;
      Search(who);
      // Onlookers: sources drawn in proportion to their fitness.
      std::vector<double> fit(sources_);
      double total = 0;
      for (int i = 0; i < sources_; ++i) total += fit[i] = Fitness(cost_of_[i]);
      for (int n = 0; n < sources_; ++n) {
        const double r = random_.Uniform() * total;
        int pick = sources_ - 1;
        double acc = 0;
        for (int i = 0; i < sources_; ++i) {
          acc += fit[i];
          if (r < acc) {
            pick = i;
            break;
          }
        }
        if (total <= 0) pick = n;  // every source failed: visit each
        who[n] = pick;
      }
      if (!OverBudget()) Search(who);
      // Scout: abandon the most tried source beyond the limit.
      int worst = static_cast<int>(std::max_element(trials_.begin(), trials_.end()) - trials_.begin());
      if (trials_[worst] > limit_ && !OverBudget()) {
        std::vector<std::vector<double>> fresh{RandomPoint()};
        std::vector<double> c = Evaluate(fresh);
        x_[worst] = fresh[0];
        cost_of_[worst] = c[0];
        trials_[worst] = 0;
      }
      Record(cycle, on_cycle);
    }
    result_.history = history_;
    result_.evaluations = evaluations_;
    return result_;
  }

 private:
  std::vector<double> RandomPoint() {
    std::vector<double> p(dims_);
    for (int j = 0; j < dims_; ++j) p[j] = lower_[j] + random_.Uniform() * (upper_[j] - lower_[j]);
    return p;
  }

  bool OverBudget() const {
    return options_.max_evaluations > 0 && evaluations_ >= options_.max_evaluations;
  }

  std::vector<double> Evaluate(const std::vector<std::vector<double>>& points) {
    std::vector<double> c = cost_(points);
    if (c.size() != points.size()) throw std::logic_error("the cost returned the wrong count");
    evaluations_ += static_cast<long>(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
      if (!std::isfinite(c[i])) c[i] = kInf;
      if (result_.best.empty() || c[i] < result_.best_cost) {
        result_.best = points[i];
        result_.best_cost = c[i];
      }
    }
    return c;
  }

  // Neighbours of the sources in `who` (in order), evaluated as one batch,
  // then greedy selection in the same order.
  void Search(const std::vector<int>& who) {
    std::vector<std::vector<double>> v(who.size());
    for (size_t n = 0; n < who.size(); ++n) {
      const int i = who[n];
      const int j = std::min(dims_ - 1, static_cast<int>(random_.Uniform() * dims_));
      int k = std::min(sources_ - 2, static_cast<int>(random_.Uniform() * (sources_ - 1)));
      if (k >= i) ++k;  // k != i
      const double phi = 2.0 * random_.Uniform() - 1.0;
      v[n] = x_[i];
      v[n][j] = std::clamp(x_[i][j] + phi * (x_[i][j] - x_[k][j]), lower_[j], upper_[j]);
    }
    std::vector<double> c = Evaluate(v);
    for (size_t n = 0; n < who.size(); ++n) {
      const int i = who[n];
      if (c[n] < cost_of_[i]) {
        x_[i] = v[n];
        cost_of_[i] = c[n];
        trials_[i] = 0;
      } else {
        ++trials_[i];
      }
    }
  }

  void Record(int cycle, const std::function<void(const AbcCycle&)>& on_cycle) {
    double sum = 0;
    int finite = 0;
    for (double c : cost_of_)
      if (std::isfinite(c)) {
        sum += c;
        ++finite;
      }
    AbcCycle row{cycle, result_.best_cost, finite ? sum / finite : kInf, evaluations_};
    history_.push_back(row);
    if (on_cycle) on_cycle(row);
  }

  const std::vector<double>& lower_;
  const std::vector<double>& upper_;
  const BatchCost& cost_;
  const AbcOptions& options_;
  PortableRandom random_;
  const int dims_, sources_, limit_;
  std::vector<std::vector<double>> x_;
  std::vector<double> cost_of_;
  std::vector<int> trials_;
  std::vector<AbcCycle> history_;
  long evaluations_ = 0;
  AbcResult result_;
};

}  // namespace

AbcResult MinimizeAbc(const std::vector<double>& lower, const std::vector<double>& upper,
                      const BatchCost& cost, const AbcOptions& options,
                      const std::function<void(const AbcCycle&)>& on_cycle) {
  if (lower.size() != upper.size()) throw std::invalid_argument("ABC bounds differ in length");
  options.Validate(static_cast<int>(lower.size()));
  for (size_t j = 0; j < lower.size(); ++j)
    if (!(std::isfinite(lower[j]) && std::isfinite(upper[j]) && lower[j] < upper[j]))
      throw std::invalid_argument("ABC bound " + std::to_string(j) + " needs finite lower < upper");
  Colony colony(lower, upper, cost, options);
  return colony.Run(on_cycle);
}

}  // namespace blockflow
