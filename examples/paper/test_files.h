// Diagram test files (docs/format.md#diagram-tests) for the facts behind
// the results page's rows: `paper_reproduce --tests DIR` writes one per run
// it reports, each bound the page's figure with a stated margin, so that a
// change that moves a figure fails `make test`, not only the page.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace blockflow::paper {

class TestFile {
 public:
  TestFile(std::string stem, std::string name, std::string diagram, std::vector<std::string> params,
           std::vector<std::string> sets = {})
      : stem_(std::move(stem)) {
    os_ << "file_format: 1\n"
        << "# The facts behind docs/RESULTS.md's rows for this run, written by\n"
        << "# `paper_reproduce --tests` (make paper-tests) from the page's own runs;\n"
        << "# each bound is the page's figure with a margin.\n"
        << "name: \"" << name << "\"\n"
        << "diagram: ../paper/" << diagram << "\n"
        << "params: [";
    for (size_t i = 0; i < params.size(); ++i) os_ << (i ? ", " : "") << params[i];
    os_ << "]\n";
    if (!sets.empty()) {
      os_ << "set: [";
      for (size_t i = 0; i < sets.size(); ++i) os_ << (i ? ", " : "") << "\"" << sets[i] << "\"";
      os_ << "]\n";
    }
    os_ << "expect:\n";
  }

  const std::string& stem() const { return stem_; }
  void Comment(const std::string& text) { os_ << "  # " << text << "\n"; }

  // min and max at value (1 -+ rel) (value > 0).
  void Metric(const std::string& signal, const std::string& of, const std::string& minus, double from, double to,
              double value, double rel, double period = 0.0) {
    Head(signal, of, minus, from, to, period);
    os_ << "    min: " << G(value * (1 - rel)) << "\n    max: " << G(value * (1 + rel)) << "\n";
  }
  void MetricMax(const std::string& signal, const std::string& of, const std::string& minus, double from,
                 double to, double max) {
    Head(signal, of, minus, from, to, 0.0);
    os_ << "    max: " << G(max) << "\n";
  }
  void Settling(const std::string& signal, const std::string& target, double max) {
    os_ << "  - settling_time: \"" << signal << "\"\n    target: \"" << target << "\"\n    max: " << G(max) << "\n";
  }
  void Overshoot(const std::string& signal, const std::string& target, double max_percent) {
    os_ << "  - overshoot: \"" << signal << "\"\n    target: \"" << target << "\"\n    max_percent: "
        << G(max_percent) << "\n";
  }
  std::string str() const { return os_.str(); }

 private:
  void Head(const std::string& signal, const std::string& of, const std::string& minus, double from, double to,
            double period) {
    os_ << "  - metric: \"" << signal << "\"\n    of: " << of << "\n";
    if (!minus.empty()) os_ << "    minus: \"" << minus << "\"\n";
    if (!std::isnan(from)) os_ << "    from: " << G(from) << "\n";
    if (!std::isnan(to)) os_ << "    to: " << G(to) << "\n";
    if (period > 0) os_ << "    period: " << G(period) << "\n";
  }
  static std::string G(double v) {
    std::ostringstream os;
    os.precision(4);
    os << v;
    return os.str();
  }

  std::string stem_;
  std::ostringstream os_;
};

}  // namespace blockflow::paper
