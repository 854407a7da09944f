// The paper's claims as the results page judges them: each quoted, with
// what "holds" means in our runs, and a verdict for each of the two
// SMC-LESO laws (the paper's sign(s), and sat(s / phi)), each with the
// numbers behind it. The page prints a summary table and the details.
#pragma once

#include <string>
#include <vector>

namespace blockflow::paper {

enum class Outcome { kHolds, kPartly, kFails };

struct Verdict {
  Outcome outcome = Outcome::kFails;
  std::string numbers;  // what was measured, for the details
  std::string reason;   // one line for the summary ("2 of 3 axes", ...)
};

// From how many of `total` checks passed.
inline Verdict FromCount(int passed, int total, std::string numbers) {
  Verdict v;
  v.outcome = passed == total ? Outcome::kHolds : passed == 0 ? Outcome::kFails : Outcome::kPartly;
  v.numbers = std::move(numbers);
  v.reason = std::to_string(passed) + " of " + std::to_string(total);
  return v;
}

struct Claim {
  std::string source;  // "Case 1", "Fig. 7", ...
  std::string quote;   // the paper's words (or, when paraphrase, ours of its argument)
  std::string test;    // what our runs must show for it to hold
  Verdict sign, sat;
  bool paraphrase = false;
};

class ClaimBook {
 public:
  void Add(Claim c) { claims_.push_back(std::move(c)); }

  std::string Summary() const {
    std::string s = "| # | where | claim (the paper's words) | sign law (the paper's) | sat law (boundary layer) |\n"
                    "|---:|:---|:---|:---|:---|\n";
    for (size_t i = 0; i < claims_.size(); ++i) {
      const Claim& c = claims_[i];
      s += "| " + std::to_string(i + 1) + " | " + c.source + " | " + Quoted(c) + " | " + Cell(c.sign) + " | " +
           Cell(c.sat) + " |\n";
    }
    return s;
  }

  std::string Details() const {
    std::string s;
    for (size_t i = 0; i < claims_.size(); ++i) {
      const Claim& c = claims_[i];
      s += std::to_string(i + 1) + ". **" + c.source + ": " + Quoted(c) + "** " + c.test + "\n" +
           "   - sign law: " + Word(c.sign.outcome) + ". " + c.sign.numbers + "\n" + "   - sat law: " +
           Word(c.sat.outcome) + ". " + c.sat.numbers + "\n";
    }
    return s;
  }

  // How many claims hold (wholly) under one law.
  int Holding(bool sat) const {
    int n = 0;
    for (const Claim& c : claims_) n += (sat ? c.sat : c.sign).outcome == Outcome::kHolds;
    return n;
  }
  int size() const { return static_cast<int>(claims_.size()); }

  static std::string Word(Outcome o) {
    return o == Outcome::kHolds ? "holds" : o == Outcome::kPartly ? "partly" : "does not hold";
  }

 private:
  static std::string Quoted(const Claim& c) {
    return c.paraphrase ? c.quote + " (our paraphrase)" : "\"" + c.quote + "\"";
  }
  static std::string Cell(const Verdict& v) {
    return "**" + Word(v.outcome) + "**" + (v.reason.empty() ? "" : " (" + v.reason + ")");
  }
  std::vector<Claim> claims_;
};

}  // namespace blockflow::paper
