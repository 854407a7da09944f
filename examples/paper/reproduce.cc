// The paper's reproduction, `make paper`: cases 1-3 and the two experiment
// analogues of diagrams/paper/, run with the tuned gains (or tuned afresh
// with --tune, five ABC seeds a controller), written as CSVs and figures
// under --out, and the results page (docs/RESULTS.md): the paper's claims
// quoted, each judged for the paper's sign law and for the boundary-layer
// law, every table, verdict and figure computed from those runs. Nothing
// on the page is typed in by hand but the paper's own words and numbers.
//
//   paper_reproduce --root . --out out/paper --results docs/RESULTS.md
//                   --figures docs/paper [--tune] [--tests DIR] [--threads N]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "analysis.h"
#include "blockflow/blocks/register.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/simulator.h"
#include "blockflow/engine/study/metrics.h"
#include "blockflow/engine/study/sweep.h"
#include "blockflow/engine/study/tune.h"
#include "blockflow/engine/tools/plot.h"
#include "claims.h"
#include "test_files.h"

namespace blockflow::paper {
namespace {

namespace fs = std::filesystem;

struct Controller {
  std::string id;                     // file names of its runs
  std::string diagram;                // diagrams/paper/<case>_<diagram>.yaml
  std::string tuned;                  // diagrams/tuned/<tuned>.params.yaml, diagrams/tuning/<tuned>.tune.yaml
  std::string title;                  // SMC-LESO
  std::string observer;               // LESO or NESO
  std::vector<std::string> overlays;  // diagrams/paper/..., applied before the tuned gains
};

const Controller kSign{"smc_leso", "smc_leso", "smc_leso", "SMC-LESO", "LESO", {}};
const Controller kSat{"smc_leso_sat", "smc_leso", "smc_leso_sat", "SMC-LESO (sat)", "LESO",
                      {"smc_leso_sat.params.yaml"}};
const Controller kNeso{"smc_neso", "smc_neso", "smc_neso", "SMC-NESO", "NESO", {}};
const Controller kLadrc{"ladrc", "ladrc", "ladrc", "LADRC", "LESO", {}};
const Controller kLadrcFf{"ladrc_ff", "ladrc", "ladrc", "LADRC (feedforward)", "LESO",
                          {"ladrc_feedforward.params.yaml"}};
// Every table has these four; the claims compare one of the first two
// (the lead) with the paper's two rivals.
const std::vector<const Controller*> kFour = {&kSign, &kSat, &kNeso, &kLadrc};
const std::vector<const Controller*> kRivals = {&kNeso, &kLadrc};
constexpr int kSeeds = 5;

using PerAxis = std::array<double, 3>;
struct Agg {
  double mean, worst, std;
};
using ByController = std::map<std::string, PerAxis>;

struct Options {
  std::string root = ".";
  std::string out = "out/paper";
  std::string results = "docs/RESULTS.md";
  std::string figures = "docs/paper";
  std::string tests;  // empty: write no test files
  bool tune = false;
  int threads = 0;
};

// Lead against rivals on one per-axis figure (lower is better): how many
// of the axes x rivals comparisons the lead wins, and the numbers.
struct Comparison {
  int won = 0, total = 0;
  std::string numbers;
};
Comparison Compare(const ByController& m, const Controller& lead, const std::vector<const Controller*>& rivals,
                   int decimals, const std::string& what) {
  Comparison c;
  for (int a = 0; a < 3; ++a)
    for (const Controller* r : rivals) {
      ++c.total;
      c.won += m.at(lead.id)[a] < m.at(r->id)[a];
    }
  c.numbers = what + ": " + lead.title + " " + Triple(m.at(lead.id), decimals);
  for (const Controller* r : rivals) c.numbers += ", " + r->title + " " + Triple(m.at(r->id), decimals);
  c.numbers += " (roll/pitch/yaw)";
  return c;
}

// Several comparisons together: holds when all are won, fails when none.
Verdict Combine(const std::vector<Comparison>& parts) {
  int won = 0, total = 0;
  std::string numbers;
  for (const Comparison& c : parts) {
    won += c.won;
    total += c.total;
    numbers += (numbers.empty() ? "" : "; ") + c.numbers;
  }
  Verdict v = FromCount(won, total, numbers);
  v.reason = std::to_string(won) + " of " + std::to_string(total) + " comparisons";
  return v;
}

// The tuned values of an overlay written by `blockflow tune`: block.param ->
// its first entry.
std::map<std::string, double> TunedValues(const std::string& path) {
  std::map<std::string, double> v;
  const YAML::Node root = YAML::LoadFile(path);
  for (const auto& block : root["blocks"])
    for (const auto& param : block.second) {
      const YAML::Node n = param.second;
      v[block.first.as<std::string>() + "." + param.first.as<std::string>()] =
          n.IsSequence() ? n[0].as<double>() : n.as<double>();
    }
  return v;
}

class Reproduction {
 public:
  explicit Reproduction(Options o) : o_(std::move(o)), registry_(BuiltinBlockRegistry()) {
    if (o_.threads <= 0) o_.threads = std::max(1u, std::thread::hardware_concurrency());
    fs::create_directories(o_.out);
    fs::create_directories(o_.figures);
    if (!o_.tests.empty()) fs::create_directories(o_.tests);
    tuned_dir_ = Path("diagrams/tuned");
    seeds_dir_ = Path("docs/tuned");
  }

  int Main();

 private:
  std::string Path(const std::string& relative) const { return (fs::path(o_.root) / relative).string(); }
  std::string Out(const std::string& name) const { return (fs::path(o_.out) / name).string(); }
  std::string Tuned(const Controller& c) const { return (fs::path(tuned_dir_) / (c.tuned + ".params.yaml")).string(); }
  std::vector<std::string> Overlays(const Controller& c) const {
    std::vector<std::string> v;
    for (const std::string& o : c.overlays) v.push_back(Path("diagrams/paper/" + o));
    v.push_back(Tuned(c));
    return v;
  }
  // The same overlays as a test file in diagrams/tests names them.
  std::vector<std::string> TestOverlays(const Controller& c) const {
    std::vector<std::string> v;
    for (const std::string& o : c.overlays) v.push_back("../paper/" + o);
    v.push_back("../tuned/" + c.tuned + ".params.yaml");
    return v;
  }

  // Runs a paper diagram with the controller's overlays (and `sets`),
  // writes its log to out/<csv>, and reads it back.
  CsvTable Run(const std::string& kase, const Controller& c, const std::vector<std::string>& sets,
               const std::string& csv) {
    LoadOptions load;
    load.overlay_files = Overlays(c);
    load.sets = sets;
    LoadedDiagram loaded = LoadDiagram(Path("diagrams/paper/" + kase + "_" + c.diagram + ".yaml"), registry_, load);
    {
      CsvSink sink(Out(csv));
      Simulator sim(*loaded.diagram, loaded.options);
      sim.SetLog(loaded.log_signals, &sink);
      sim.Run();
    }
    ++runs_;
    return ReadCsv(Out(csv));
  }

  void Tune();
  void Tuning();
  void Case1();
  void Case2();
  void JudgeCase2();
  void Case3();
  void JudgeCase3();
  void BoundaryLayer();
  void Experiment1();
  void Experiment2();
  void WritePage();
  void Test(const TestFile& f);

  std::string Figure(const std::string& name, const std::string& csv, const std::vector<PlotPanel>& panels,
                     const std::string& title, const std::string& unit = "", const std::string& xlabel = "t (s)");
  std::string EffortTable(const std::map<std::string, LawEffort>& effort,
                          const std::vector<const Controller*>& controllers, const std::string& window);

  // A claim judged for both leads.
  template <typename Judge>
  void Judge2(const std::string& source, const std::string& quote, const std::string& test, Judge judge,
              bool paraphrase = false) {
    claims_.Add({source, quote, test, judge(kSign), judge(kSat), paraphrase});
  }

  Options o_;
  BlockRegistry registry_;
  std::string tuned_dir_, seeds_dir_;
  ClaimBook claims_;
  std::ostringstream page_;  // the sections after the claims, in order
  std::ostringstream conclusion_;
  int runs_ = 0;
  double tune_seconds_ = 0.0;
  // Shared between the sections.
  std::map<std::string, double> best_objective_;  // by tuned stem: the least over the seeds
  ByController case1_estimate_ratio_;             // RMS(z3 - f) / RMS(f)
  ByController case3_estimate_ratio_;             // at dM = 3, the band-limited reading
  std::map<std::string, LawEffort> case1_effort_;
  struct {
    std::map<std::string, std::array<Agg, 3>> err, effort;  // over the Monte Carlo, by id
    std::map<std::string, LawEffort> run0_effort;
  } case2_;
  std::map<std::string, double> case3_mean_err_;           // "<reading> <dM> <id>" -> deg
  std::map<std::string, ByController> case3_est_ratio_;    // "<reading> <dM>" -> RMS(z3 - f) / RMS(f)
  // One figure a case and controller, lower is better, for the conclusion.
  std::map<std::string, std::map<std::string, double>> scores_;  // what -> id -> value
  std::string Winners(const Controller& lead) const;
};

// For each scored figure, the controller (of the lead and the rivals) with
// the least value.
std::string Reproduction::Winners(const Controller& lead) const {
  std::string s;
  for (const auto& [what, by_id] : scores_) {
    const Controller* best = &lead;
    for (const Controller* r : kRivals)
      if (by_id.at(r->id) < by_id.at(best->id)) best = r;
    s += (s.empty() ? "" : "; ") + what + ": " + best->title;
  }
  return s;
}

// ---------------------------------------------------------------------------
// Figures.

std::string Reproduction::Figure(const std::string& name, const std::string& csv,
                                 const std::vector<PlotPanel>& panels, const std::string& title,
                                 const std::string& unit, const std::string& xlabel) {
  PlotRequest r;
  r.csv = {csv};
  r.panels = panels;
  r.title = title;
  r.unit = unit;
  r.xlabel = xlabel;
  // Small enough that a figure of chattering torques stays under 150 kB.
  r.width = 760;
  r.height = panels.size() > 1 ? 200 : 300;
  r.out = Out(name + ".png");
  Plot(r);
  fs::copy_file(r.out, fs::path(o_.figures) / (name + ".png"), fs::copy_options::overwrite_existing);
  const std::string link = (fs::path(o_.figures).filename() / (name + ".png")).string();
  return "![" + title + "](" + link + ")\n";
}

// Panels, one per axis, each with the columns "<axis> <name>" for `names`.
std::vector<PlotPanel> AxisPanels(const std::vector<std::string>& names, const std::string& unit) {
  std::vector<PlotPanel> panels;
  for (const char* axis : kAxes) {
    PlotPanel p;
    for (const std::string& n : names) p.signals.push_back(std::string(axis) + " " + n);
    p.ylabel = std::string(axis) + (unit.empty() ? "" : " (" + unit + ")");
    panels.push_back(p);
  }
  return panels;
}

std::vector<std::string> Titles(const std::vector<const Controller*>& cs) {
  std::vector<std::string> v;
  for (const Controller* c : cs) v.push_back(c->title);
  return v;
}

std::string Reproduction::EffortTable(const std::map<std::string, LawEffort>& effort,
                                      const std::vector<const Controller*>& controllers, const std::string& window) {
  Table t({"controller", "chatter: mean abs(u_k - u_(k-1)) per sample, roll/pitch/yaw (N m)",
           "RMS torque, roll/pitch/yaw (N m)", "samples with a rotor clamped (of " + window + ")"});
  for (const Controller* c : controllers) {
    const LawEffort& e = effort.at(c->id);
    t.Row({c->title, Triple(e.chatter, 4), Triple(e.rms, 4),
           std::to_string(e.clamped) + " of " + std::to_string(e.hits)});
  }
  return t.str();
}

void Reproduction::Test(const TestFile& f) {
  if (o_.tests.empty()) return;
  WriteFileAtomically((fs::path(o_.tests) / (f.stem() + ".test.yaml")).string(), f.str());
}

// ---------------------------------------------------------------------------
// Tuning.

// --tune: every controller's ABC search with seeds 1..5 (each its own
// directory under out/tune), the best of them copied to out/tune as the
// gains the runs use.
void Reproduction::Tune() {
  const auto start = std::chrono::steady_clock::now();
  const std::string dir = Out("tune");
  for (const Controller* c : kFour) {
    double best = INFINITY;
    int best_seed = 0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      TuneSpec spec = LoadTuneSpec(Path("diagrams/tuning/" + c->tuned + ".tune.yaml"));
      spec.abc.seed = static_cast<uint32_t>(seed);
      const TuneOutcome outcome = RunTune(spec, registry_, o_.threads, false);
      const std::string seed_dir = dir + "/seed" + std::to_string(seed);
      WriteTuneOutputs(spec, outcome, registry_, seed_dir);
      std::cerr << "tuned " << c->title << ", seed " << seed << ": " << outcome.before << " -> "
                << outcome.best_cost() << " in " << outcome.abc.evaluations << " evaluations\n";
      if (outcome.best_cost() < best) {
        best = outcome.best_cost();
        best_seed = seed;
      }
    }
    for (const char* ext : {".params.yaml", ".history.csv"})
      fs::copy_file(dir + "/seed" + std::to_string(best_seed) + "/" + c->tuned + ext, dir + "/" + c->tuned + ext,
                    fs::copy_options::overwrite_existing);
  }
  tuned_dir_ = dir;
  seeds_dir_ = dir;
  tune_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The spread over the seeds, the bounds, and the paper's Fig. 7.
void Reproduction::Tuning() {
  Table spread({"controller", "gains tuned", "evaluations a search", "best objective per seed 1-5",
                "least / median / largest", "kept (least)", "on a bound"});
  std::vector<double> cycles;
  std::vector<std::pair<std::string, std::vector<double>>> histories;
  std::string bound_notes;
  for (const Controller* c : kFour) {
    const TuneSpec spec = LoadTuneSpec(Path("diagrams/tuning/" + c->tuned + ".tune.yaml"));
    std::vector<double> finals;
    double evaluations = 0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const CsvTable h = ReadCsv((fs::path(seeds_dir_) / ("seed" + std::to_string(seed)) /
                                  (c->tuned + ".history.csv")).string());
      finals.push_back(Col(h, "best").back());
      evaluations = Col(h, "evaluations").back();
    }
    std::vector<double> sorted = finals;
    std::sort(sorted.begin(), sorted.end());
    best_objective_[c->tuned] = sorted.front();
    const std::map<std::string, double> kept = TunedValues(Tuned(*c));
    std::string names, kept_text, on_bound;
    for (const TuneParameter& p : spec.parameters) {
      names += (names.empty() ? "" : ", ") + p.name;
      const double v = kept.at(p.name);
      kept_text += (kept_text.empty() ? "" : ", ") + p.name + " = " + Num(v, 4);
      const double span = p.upper - p.lower;
      if (v <= p.lower + 1e-3 * span || v >= p.upper - 1e-3 * span)
        on_bound += (on_bound.empty() ? "" : ", ") + p.name + " at " + Num(v >= p.upper - 1e-3 * span ? p.upper : p.lower, 4) +
                    " (bounds [" + Num(p.lower, 4) + ", " + Num(p.upper, 4) + "])";
    }
    std::string per_seed;
    for (double f : finals) per_seed += (per_seed.empty() ? "" : ", ") + Fixed(f, 4);
    if (!on_bound.empty()) bound_notes += (bound_notes.empty() ? "" : "; ") + c->title + "'s " + on_bound;
    spread.Row({c->title, std::to_string(spec.parameters.size()) + ": " + names, Fixed(evaluations, 0), per_seed,
                Fixed(sorted.front(), 4) + " / " + Fixed(sorted[kSeeds / 2], 4) + " / " + Fixed(sorted.back(), 4),
                kept_text, on_bound.empty() ? "none" : on_bound});
    const CsvTable h = ReadCsv((fs::path(seeds_dir_) / (c->tuned + ".history.csv")).string());
    if (cycles.empty()) cycles = h.data[0];
    std::vector<double> b = Col(h, "best");
    b.resize(cycles.size(), b.back());
    histories.push_back({c->title, b});
  }
  WriteColumns(Out("case1_abc.csv"), "cycle", cycles, histories);
  PlotPanel abc_panel{Titles(kFour), "best objective (eq. 29)", {}};
  const std::string fig7 = Figure("case1_abc", Out("case1_abc.csv"), {abc_panel},
                                  "ABC convergence, the kept seed of each controller (paper Fig. 7)", "", "ABC cycle");

  page_ << "## Tuning\n\n"
        << "Every controller is tuned by the same procedure and effort: the ABC search of "
           "`diagrams/tuning/*.tune.yaml` (colony 20, 30 cycles, so about 610 evaluations), on Case 1 "
           "(`diagrams/paper/case1_*.yaml`), objective eq. 29 summed over the three axes with w1 = 1 and "
           "w2 = 0.01 (our choice: the paper gives no weights; w2 charges the torque's energy a little so "
           "that the search does not buy ITAE with any torque), run with seeds 1 to 5; the seed with the "
           "least objective is kept (`diagrams/tuned/`, its history in `docs/tuned/`, every seed's in "
           "`docs/tuned/seed*/`). The controllers tune different numbers of gains (below), so equal effort "
           "means equal evaluations, not equal dimensions.\n\n"
        << spread.str() << "\n"
        << "Bounds: widened from the first tuning's (the LESO bandwidth from 100 to 400 rad/s, the NESO's "
           "betas 4 times, the surface slopes k and c from 10 to 20, eta from 3 to 10 N m). On a bound "
           "still: "
        << (bound_notes.empty() ? "nothing" : bound_notes)
        << ". An observer at its upper bound is what this model rewards: its plant measures the angles "
           "without noise and its observers are continuous, so a faster observer is never worse; on a "
           "vehicle the bound is set by sensor noise and the sampling rate, which the model does not have. "
           "The gains are therefore the model's, not a flight controller's.\n\n"
        << fig7 << "\n";

  Judge2("Fig. 7", "the SMC-LESO obtained the smallest value",
         "Holds when the lead's least objective over the five seeds is below each rival's.",
         [&](const Controller& lead) {
           int won = 0;
           std::string numbers = "least objective over 5 seeds: " + lead.title + " " +
                                 Fixed(best_objective_[lead.tuned], 4);
           for (const Controller* r : kRivals) {
             won += best_objective_[lead.tuned] < best_objective_[r->tuned];
             numbers += ", " + r->title + " " + Fixed(best_objective_[r->tuned], 4);
           }
           return FromCount(won, 2, numbers);
         });
}

// ---------------------------------------------------------------------------
// Case 1.

void Reproduction::Case1() {
  const double targets[3] = {57 * kDeg, -86 * kDeg, 115 * kDeg};
  const char* target_text[3] = {"57 deg", "-86 deg", "115 deg"};
  std::map<std::string, CsvTable> runs;
  for (const Controller* c : kFour) runs[c->id] = Run("case1", *c, {}, "case1_" + c->id + ".csv");

  Table table({"controller", "axis", "ITAE (rad s^2)", "rise 10-90 % (s)", "settling 2 % (s)", "overshoot (%)",
               "AME 5-10 s (deg)", "estimate error RMS(z3 - f) 1-10 s (rad/s^2)", "RMS(f) (rad/s^2)",
               "estimate within RMS(f) / 4 after (s)"});
  ByController itae, rise, settle, ss, est, est_settle;
  for (const Controller* c : kFour) {
    const CsvTable& t = runs[c->id];
    const std::vector<double>& time = t.data[0];
    TestFile test("paper_case1_" + c->id, "Case 1, " + c->title + ": the page's figures per axis",
                  "case1_" + c->diagram + ".yaml", TestOverlays(*c));
    for (int a = 0; a < 3; ++a) {
      const std::string i = "[" + std::to_string(a) + "]";
      const std::vector<double> e = TrackingError(t, a);
      const std::vector<double> f = Col(t, "lumped.y" + i);
      const StepInfo s = MeasureStep(time, Col(t, "plant.angles" + i), 0.0, targets[a], 0.0);
      itae[c->id][a] = Itae(time, e);
      rise[c->id][a] = s.rise_time;
      settle[c->id][a] = s.settling_time;
      const double ame = WindowStats(time, e, 5, 10).ame;
      ss[c->id][a] = ame / kDeg;
      est[c->id][a] = WindowStats(time, EstimateError(t, a), 1, 10).rms;
      const double f_rms = WindowStats(time, f, 1, 10).rms;
      case1_estimate_ratio_[c->id][a] = est[c->id][a] / f_rms;
      // Converged: within a quarter of the disturbance's RMS for the rest of
      // the run; an estimate still outside it in the last 0.5 s never did.
      const double settled = SettledAfter(time, EstimateError(t, a), 0.25 * f_rms);
      est_settle[c->id][a] = settled > 9.5 ? 10.0 : settled;
      table.Row({c->title, kAxes[a], Fixed(itae[c->id][a], 4), Fixed(s.rise_time, 3), Fixed(s.settling_time, 3),
                 Fixed(s.overshoot_percent, 2), Fixed(ss[c->id][a], 4), Num(est[c->id][a]), Num(f_rms),
                 est_settle[c->id][a] >= 10.0 ? "not in 10 s" : Fixed(est_settle[c->id][a], 2)});
      test.Comment(kAxes[a]);
      test.Metric("plant.angles" + i, "itae", "ref.y" + i, NAN, NAN, itae[c->id][a], 0.03);
      test.Settling("plant.angles" + i, target_text[a], s.settling_time * 1.03);
      test.Overshoot("plant.angles" + i, target_text[a], s.overshoot_percent * 1.1 + 0.05);
      test.MetricMax("plant.angles" + i, "ame", "ref.y" + i, 5, 10, ame * 1.5 + 1e-6);
      test.Metric("observer.z[" + std::to_string(3 * a + 2) + "]", "rms", "lumped.y" + i, 1, 10, est[c->id][a], 0.05);
    }
    case1_effort_[c->id] = MeasureEffort(t, 0, 10);
    scores_["least Case 1 ITAE (sum of the axes)"][c->id] = itae[c->id][0] + itae[c->id][1] + itae[c->id][2];
    scores_["least Case 1 chatter"][c->id] = case1_effort_[c->id].mean_chatter();
    for (int a = 0; a < 3; ++a)
      test.Metric("ctrl.u[" + std::to_string(a) + "]", "chatter", "", NAN, NAN, case1_effort_[c->id].chatter[a], 0.05,
                  kLawPeriod);
    Test(test);
  }

  // Figures, one CSV of combined columns each, as the paper's figures are.
  const std::vector<double>& time = runs[kSign.id].data[0];
  std::vector<std::pair<std::string, std::vector<double>>> att, err, dist;
  for (int a = 0; a < 3; ++a) {
    const std::string ax = kAxes[a], i = "[" + std::to_string(a) + "]";
    att.push_back({ax + " reference", Col(runs[kSign.id], "ref.y" + i)});
    for (const Controller* c : kFour) {
      att.push_back({ax + " " + c->title, Col(runs[c->id], "plant.angles" + i)});
      err.push_back({ax + " " + c->title, TrackingError(runs[c->id], a)});
    }
    for (const Controller* c : {&kSign, &kSat, &kNeso}) {
      dist.push_back({ax + " true f (" + c->title + " run)", Col(runs[c->id], "lumped.y" + i)});
      dist.push_back({ax + " " + c->observer + " z3 (" + c->title + ")",
                      Col(runs[c->id], "observer.z[" + std::to_string(3 * a + 2) + "]")});
    }
  }
  WriteColumns(Out("case1_attitudes.csv"), "t", time, att);
  WriteColumns(Out("case1_errors.csv"), "t", time, err);
  WriteColumns(Out("case1_disturbance.csv"), "t", time, dist);
  std::vector<std::string> names = Titles(kFour);
  names.insert(names.begin(), "reference");
  const std::string fig5 = Figure("case1_attitudes", Out("case1_attitudes.csv"), AxisPanels(names, "deg"),
                                  "Case 1: attitudes against the references (paper Fig. 5)", "deg");
  const std::string fig6 = Figure("case1_errors", Out("case1_errors.csv"), AxisPanels(Titles(kFour), "deg"),
                                  "Case 1: tracking errors (paper Fig. 6)", "deg");
  std::vector<std::string> dist_names;
  for (const Controller* c : {&kSign, &kSat, &kNeso}) {
    dist_names.push_back("true f (" + c->title + " run)");
    dist_names.push_back(c->observer + " z3 (" + c->title + ")");
  }
  const std::string fig4 = Figure("case1_disturbance", Out("case1_disturbance.csv"), AxisPanels(dist_names, "rad/s^2"),
                                  "Case 1: the true lumped disturbance and the observers' estimates (paper Fig. 4)");

  page_ << "## Case 1: steps with the wind gust\n\n"
        << "Steps of 57, -86 and 115 deg at t = 0 from rest, the Gauss-Markov gust of eq. 2 on all three "
           "axes (`diagrams/paper/case1_*.yaml`, 10 s). Rise, settling and overshoot as MATLAB's `stepinfo`; "
           "ITAE per axis with w1 = 1, w2 = 0; the true lumped disturbance is f = accel - b tau with the "
           "applied torque tau, the quantity z3 estimates. The estimate's convergence time is the last time "
           "abs(z3 - f) exceeds a quarter of RMS(f) (our choice of band; \"not in 10 s\" when it is still "
           "outside it in the last 0.5 s, counted as 10 s).\n\n"
        << table.str() << "\n"
        << "What each law asks of the rotors over the 10 s (at the law's 50 Hz samples):\n\n"
        << EffortTable(case1_effort_, kFour, "the run's samples") << "\n"
        << fig5 << "\n" << fig4 << "\n" << fig6 << "\n";

  Judge2("Case 1", "SMC-LESO has the fastest tracking speed compared with other controllers",
         "Judged by rise time (10-90 %) and by settling time (2 %), each axis against each rival.",
         [&](const Controller& lead) {
           return Combine({Compare(rise, lead, kRivals, 3, "rise s"), Compare(settle, lead, kRivals, 3, "settling s")});
         });
  Judge2("Case 1", "the LESO performs higher prediction accuracy and faster convergence speed than the NESO",
         "The lead's LESO against the NESO of SMC-NESO: RMS(z3 - f) over 1-10 s, and the time after which "
         "abs(z3 - f) stays within RMS(f) / 4 (10 s: never), each axis.",
         [&](const Controller& lead) {
           return Combine({Compare(est, lead, {&kNeso}, 3, "RMS(z3 - f) rad/s^2"),
                           Compare(est_settle, lead, {&kNeso}, 2, "converged after s")});
         });
  Judge2("Case 1", "the SMC-LESO demonstrates the highest tracking accuracy",
         "Judged by ITAE over the 10 s and by the steady-state error (AME over 5-10 s), each axis against "
         "each rival.",
         [&](const Controller& lead) {
           return Combine({Compare(itae, lead, kRivals, 4, "ITAE"), Compare(ss, lead, kRivals, 4, "AME 5-10 s deg")});
         });
}

// ---------------------------------------------------------------------------
// Case 2.

// Mean, worst and (population) std of one metric over a sweep's runs.
Agg Aggregate(const SweepOutcome& o, size_t metric) {
  std::vector<double> v;
  for (const SweepRun& r : o.runs)
    if (r.outcome.ok) v.push_back(r.outcome.values[metric]);
  if (v.size() != o.runs.size()) throw std::runtime_error("a case 2 run failed");
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double var = 0.0;
  for (double x : v) var += (x - mean) * (x - mean);
  return Agg{mean, *std::max_element(v.begin(), v.end()), std::sqrt(var / static_cast<double>(v.size()))};
}

void Reproduction::Case2() {
  std::vector<const Controller*> five = kFour;
  five.push_back(&kLadrcFf);
  Table table({"controller", "axis", "RMS error mean (deg)", "worst", "std", "RMS torque mean (N m)", "worst", "std"});
  std::map<std::string, std::array<Agg, 3>>& err = case2_.err;
  std::map<std::string, std::array<Agg, 3>>& effort = case2_.effort;
  std::map<std::string, CsvTable> one_run;
  std::map<std::string, LawEffort>& run0_effort = case2_.run0_effort;
  std::map<std::string, std::vector<std::vector<double>>> per_run_error;  // [axis][run], deg
  size_t num_runs = 0;
  std::string inertia_of_run0, inertia_set;
  std::ostringstream gtest;  // the Monte Carlo table for tests/diagrams/paper_case2_test.cc
  gtest.precision(6);
  for (const Controller* c : five) {
    SweepSpec spec = LoadSweepSpec(Path("diagrams/paper/case2_" + c->diagram + ".sweep.yaml"));
    spec.base.load.overlay_files = Overlays(*c);
    SweepOutcome o = RunSweep(spec, registry_, o_.threads, 0, SIZE_MAX, false);
    runs_ += static_cast<int>(o.runs.size());
    num_runs = o.runs.size();
    WriteSweepSummary(o, Out("case2_" + c->id + ".summary.csv"));
    per_run_error[c->id].assign(3, {});
    gtest << "    {\"" << c->id << "\", \"" << c->diagram << "\", {";
    for (size_t k = 0; k < c->overlays.size(); ++k) gtest << (k ? ", " : "") << "\"" << c->overlays[k] << "\"";
    gtest << "}, \"" << c->tuned << "\",\n     {";
    for (int a = 0; a < 3; ++a) {
      err[c->id][a] = Aggregate(o, a);
      effort[c->id][a] = Aggregate(o, 3 + a);
      for (const SweepRun& r : o.runs) per_run_error[c->id][a].push_back(r.outcome.values[a] / kDeg);
      table.Row({c->title, kAxes[a], Fixed(err[c->id][a].mean / kDeg, 4), Fixed(err[c->id][a].worst / kDeg, 4),
                 Fixed(err[c->id][a].std / kDeg, 4), Fixed(effort[c->id][a].mean, 4), Fixed(effort[c->id][a].worst, 4),
                 Fixed(effort[c->id][a].std, 4)});
      gtest << (a ? ", " : "") << "{" << Fixed(err[c->id][a].mean / kDeg, 4) << ", " << Fixed(err[c->id][a].worst / kDeg, 4)
            << ", " << Fixed(err[c->id][a].std / kDeg, 4) << "}";
    }
    gtest << "},\n     {";
    for (int a = 0; a < 3; ++a)
      gtest << (a ? ", " : "") << "{" << Fixed(effort[c->id][a].mean, 4) << ", " << Fixed(effort[c->id][a].worst, 4)
            << ", " << Fixed(effort[c->id][a].std, 4) << "}";
    gtest << "}},\n";
    // Run 0 again, logged, for the time plots and the chatter.
    const std::vector<double>& s = o.runs[0].values;
    std::ostringstream set;
    set.precision(17);
    set << "plant.inertia_scale=[" << s[0] << ", " << s[1] << ", " << s[2] << "]";
    inertia_set = set.str();
    inertia_of_run0 = Fixed(s[0], 3) + ", " + Fixed(s[1], 3) + ", " + Fixed(s[2], 3);
    one_run[c->id] = Run("case2", *c, {inertia_set}, "case2_" + c->id + "_run0.csv");
    run0_effort[c->id] = MeasureEffort(one_run[c->id], 0, 10);
    scores_["least Case 2 mean RMS error"][c->id] = (err[c->id][0].mean + err[c->id][1].mean + err[c->id][2].mean) / 3;
    TestFile test("paper_case2_" + c->id + "_run0",
                  "Case 2, " + c->title + ", Monte Carlo run 0 (the run the page plots): RMS tracking error, "
                  "RMS torque and chatter per axis",
                  "case2_" + c->diagram + ".yaml", TestOverlays(*c), {inertia_set});
    for (int a = 0; a < 3; ++a) {
      const std::string i = "[" + std::to_string(a) + "]";
      const CsvTable& t = one_run[c->id];
      test.Metric("plant.angles" + i, "rms", "ref.y" + i, NAN, NAN, WindowStats(t.data[0], TrackingError(t, a), 0, 10).rms,
                  0.03);
      test.Metric("ctrl.u" + i, "rms", "", NAN, NAN, run0_effort[c->id].rms[a], 0.03);
      test.Metric("ctrl.u" + i, "chatter", "", NAN, NAN, run0_effort[c->id].chatter[a], 0.05, kLawPeriod);
    }
    Test(test);
  }
  if (!o_.tests.empty())
    WriteFileAtomically((fs::path(o_.root) / "tests/diagrams/paper_case2_table.inc").string(),
                        "// Written by `paper_reproduce --tests` (make paper-tests) from the page's runs:\n"
                        "// {id, diagram, overlays, tuned, RMS error mean/worst/std deg, RMS torque N m}.\n" +
                            gtest.str());

  const std::vector<double>& time = one_run[kSign.id].data[0];
  std::vector<std::pair<std::string, std::vector<double>>> att, torque, spread;
  for (int a = 0; a < 3; ++a) {
    const std::string ax = kAxes[a];
    const std::string i = "[" + std::to_string(a) + "]";
    att.push_back({ax + " reference", Col(one_run[kSign.id], "ref.y" + i)});
    for (const Controller* c : five) {
      att.push_back({ax + " " + c->title, Col(one_run[c->id], "plant.angles" + i)});
      torque.push_back({ax + " " + c->title, Col(one_run[c->id], "ctrl.u" + i)});
      spread.push_back({ax + " " + c->title, per_run_error[c->id][a]});
    }
  }
  WriteColumns(Out("case2_tracking.csv"), "t", time, att);
  WriteColumns(Out("case2_torques.csv"), "t", time, torque);
  std::vector<double> index(num_runs);
  std::iota(index.begin(), index.end(), 0.0);
  WriteColumns(Out("case2_spread.csv"), "run", index, spread);
  std::vector<std::string> names = Titles(five);
  names.insert(names.begin(), "reference");
  const std::string fig8 = Figure("case2_tracking", Out("case2_tracking.csv"), AxisPanels(names, "deg"),
                                  "Case 2, run 0: tracking (paper Fig. 8)", "deg");
  const std::string fig9 = Figure("case2_torques", Out("case2_torques.csv"), AxisPanels(Titles(five), "N m"),
                                  "Case 2, run 0: control torques (paper Fig. 9)");
  const std::string fig_spread = Figure("case2_spread", Out("case2_spread.csv"), AxisPanels(Titles(five), "deg"),
                                        "Case 2: RMS tracking error of every Monte Carlo run", "", "Monte Carlo run");

  const std::map<std::string, double> sign_gains = TunedValues(Tuned(kSign));
  double ratio = 0.0;
  for (int a = 0; a < 3; ++a) ratio += run0_effort[kSign.id].chatter[a] / run0_effort[kSat.id].chatter[a] / 3.0;
  page_ << "## Case 2: sine references, uncertain inertia\n\n"
        << "Sines of 30, 30 and 45 deg at 0.2, 0.25 and 0.1 Hz (our choice: the paper does not give them; "
           "slow enough for the rotors, different per axis so that the couplings act), no wind; the plant's "
           "inertia is I (1 + U[0, 0.25]) per axis, drawn by a Monte Carlo sweep of "
        << num_runs
        << " runs (`diagrams/paper/case2_*.sweep.yaml`, seed 7, the same draws for every controller), while "
           "the laws keep the nominal b. RMS over the whole 10 s; control effort is the RMS of the law's "
           "torque. Run 0 (inertia scale "
        << inertia_of_run0
        << ") is plotted, and its chatter is below. LADRC (feedforward) is LADRC with the reference's rate "
           "and acceleration fed forward (`ladrc` `feedforward: reference`, not the paper's law; "
           "`diagrams/paper/ladrc_feedforward.params.yaml`), at LADRC's tuned gains.\n\n"
        << table.str() << "\n"
        << "Run 0, what each law asks of the rotors:\n\n"
        << EffortTable(run0_effort, five, "the run's samples") << "\n"
        << "The sign law switches the torque by up to 2 eta between samples (tuned eta = "
        << Num(sign_gains.at("ctrl.eta"), 3) << " N m), so its chatter is " << Fixed(ratio, 1)
        << " times the sat law's on average over the axes. LADRC's mean RMS error, "
        << Fixed(err[kLadrc.id][0].mean / kDeg, 2) << "/" << Fixed(err[kLadrc.id][1].mean / kDeg, 2) << "/"
        << Fixed(err[kLadrc.id][2].mean / kDeg, 2)
        << " deg, is a lag structural to the paper's law u0 = omega_c^2 (r - z1) - 2 omega_c z2 "
           "(docs/paper_blocks.md#ladrc), which feeds forward neither rdot nor rddot: with the feedforward "
           "it is "
        << Fixed(err[kLadrcFf.id][0].mean / kDeg, 3) << "/" << Fixed(err[kLadrcFf.id][1].mean / kDeg, 3) << "/"
        << Fixed(err[kLadrcFf.id][2].mean / kDeg, 3) << " deg.\n\n"
        << fig8 << "\n" << fig9 << "\n" << fig_spread << "\n";

}

// The claims of case 2, from its Monte Carlo and run 0.
void Reproduction::JudgeCase2() {
  auto& err = case2_.err;
  auto& effort = case2_.effort;
  auto& run0_effort = case2_.run0_effort;
  Judge2("Case 2",
         "all the proposed controllers have the satisfied robustness even in the presence of parameters "
         "uncertainties",
         "Our reading: each of the three controllers (with the lead as SMC-LESO) is insensitive to the "
         "inertia, its worst RMS error over the 200 draws at most 1.25 times its mean, and accurate, its "
         "mean RMS error below 1 deg, on every axis (both thresholds our choice).",
         [&](const Controller& lead) {
           int passed = 0;
           std::string numbers;
           for (const Controller* c : {&lead, &kNeso, &kLadrc}) {
             bool insensitive = true, accurate = true;
             for (int a = 0; a < 3; ++a) {
               insensitive = insensitive && err[c->id][a].worst <= 1.25 * err[c->id][a].mean;
               accurate = accurate && err[c->id][a].mean / kDeg < 1.0;
             }
             passed += insensitive + accurate;
             numbers += (numbers.empty() ? "" : "; ") + c->title + ": worst/mean ";
             for (int a = 0; a < 3; ++a) numbers += (a ? "/" : "") + Fixed(err[c->id][a].worst / err[c->id][a].mean, 3);
             numbers += ", mean ";
             for (int a = 0; a < 3; ++a) numbers += (a ? "/" : "") + Fixed(err[c->id][a].mean / kDeg, 3);
             numbers += " deg";
           }
           Verdict v = FromCount(passed, 6, numbers);
           v.reason = std::to_string(passed) + " of 6 checks: insensitive and accurate, 3 controllers";
           return v;
         });
  Judge2("Case 2", "the SMC-LESO performs best both in tracking performance and in control law",
         "Tracking: the least mean RMS error over the 200 draws; control law: the least mean RMS torque and "
         "the least chatter (run 0); each axis against each rival.",
         [&](const Controller& lead) {
           ByController mean_err, mean_torque, chatter;
           for (const Controller* c : {&lead, &kNeso, &kLadrc})
             for (int a = 0; a < 3; ++a) {
               mean_err[c->id][a] = err[c->id][a].mean / kDeg;
               mean_torque[c->id][a] = effort[c->id][a].mean;
               chatter[c->id][a] = run0_effort[c->id].chatter[a];
             }
           return Combine({Compare(mean_err, lead, kRivals, 4, "mean RMS error deg"),
                           Compare(mean_torque, lead, kRivals, 4, "mean RMS torque N m"),
                           Compare(chatter, lead, kRivals, 4, "chatter N m")});
         });
}

// ---------------------------------------------------------------------------
// Case 3.

void Reproduction::Case3() {
  // Steady windows: the last 2 s of each reference level (levels change at 1, 5 and 9 s).
  const std::vector<std::pair<double, double>> windows = {{3, 5}, {7, 9}, {11, 12}};
  struct Reading {
    std::string name, set, label;
  };
  const Reading readings[2] = {
      {"band", "white=0", "band-limited, variance (dM/3)^2 (the paper's covariance 0.01 at dM = 0.3)"},
      {"white", "white=1", "uniform white at 50 Hz, variance dM^2/3 (the first reading)"}};
  auto& mean_err = case3_mean_err_;
  auto& est_ratio = case3_est_ratio_;
  std::string sections;
  for (const Reading& reading : readings) {
    Table table({"dM (rad/s^2)", "controller", "roll RMS error (deg)", "pitch", "yaw", "mean of axes",
                 "estimate error RMS(z3 - f) 1-12 s, r/p/y (rad/s^2)", "RMS(z3 - f) / RMS(f)",
                 "disturbance std r/p/y (rad/s^2)"});
    std::map<std::string, LawEffort> effort;
    std::string figures;
    // The band reading also runs without the disturbance: each law's floor.
    const std::vector<std::string> levels =
        reading.name == "band" ? std::vector<std::string>{"0", "0.3", "3"} : std::vector<std::string>{"0.3", "3"};
    for (const std::string& dm : levels) {
      const std::string dm_name = dm == "3" ? "3" : dm == "0.3" ? "0_3" : "0";
      std::map<std::string, CsvTable> runs;
      for (const Controller* c : kFour) {
        const std::string stem = "case3_" + c->id + "_" + reading.name + "_dM" + dm_name;
        const std::vector<std::string> sets = {"dM=" + dm, reading.set};
        const CsvTable t = Run("case3", *c, sets, stem + ".csv");
        PerAxis e{}, ratio{}, d_std{};
        std::string est;
        TestFile test("paper_" + stem,
                      "Case 3, " + c->title + ", dM = " + dm + ", " + reading.name + " disturbance: steady tracking error on each level",
                      "case3_" + c->diagram + ".yaml", TestOverlays(*c), sets);
        for (int a = 0; a < 3; ++a) {
          const std::string i = "[" + std::to_string(a) + "]";
          const std::vector<double> err = TrackingError(t, a);
          e[a] = RmsOver(t.data[0], err, windows) / kDeg;
          const double est_rms = WindowStats(t.data[0], EstimateError(t, a), 1, 12).rms;
          ratio[a] = dm == "0" ? NAN : est_rms / WindowStats(t.data[0], Col(t, "lumped.y" + i), 1, 12).rms;
          d_std[a] = WindowStats(t.data[0], Col(t, "noise.y" + i), 0, 12).std;
          est += (a ? "/" : "") + Num(est_rms);
          for (const auto& [from, to] : windows) {
            const double to_closed = to == 12 ? 12 : to - 0.01;
            test.Metric("plant.angles" + i, "rms", "ref.y" + i, from, to_closed,
                        WindowStats(t.data[0], err, from, to_closed).rms, 0.1);
          }
        }
        const double mean = (e[0] + e[1] + e[2]) / 3.0;
        mean_err[reading.name + " " + dm + " " + c->id] = mean;
        est_ratio[reading.name + " " + dm][c->id] = ratio;
        if (reading.name == "band" && dm == "3") {
          case3_estimate_ratio_[c->id] = ratio;
          scores_["least Case 3 error at dM = 3"][c->id] = mean;
        }
        table.Row({dm, c->title, Fixed(e[0], 4), Fixed(e[1], 4), Fixed(e[2], 4), Fixed(mean, 4), est, Triple(ratio, 3),
                   Triple(d_std, 3)});
        if (dm == "3") effort[c->id] = MeasureEffort(t, 0, 12);
        if (dm != "0") Test(test);
        runs[c->id] = t;
      }
      if (dm == "0") continue;
      std::vector<std::pair<std::string, std::vector<double>>> cols;
      for (int a = 0; a < 3; ++a) {
        const std::string i = "[" + std::to_string(a) + "]";
        cols.push_back({std::string(kAxes[a]) + " disturbance", Col(runs[kSign.id], "noise.y" + i)});
        for (const Controller* c : kFour) {
          std::vector<double> e = TrackingError(runs[c->id], a);
          for (double& x : e) x /= kDeg;
          cols.push_back({std::string(kAxes[a]) + " " + c->title, e});
        }
      }
      const std::string name = "case3_" + reading.name + "_dM" + dm_name;
      WriteColumns(Out(name + ".csv"), "t", runs[kSign.id].data[0], cols);
      figures += Figure(name, Out(name + ".csv"), AxisPanels(Titles(kFour), "deg"),
                        "Case 3, " + reading.name + " disturbance, dM = " + dm + ": tracking errors (paper Fig. " +
                            (dm == "3" ? "11" : "10") + ")") +
                 "\n";
    }
    sections += "### " + std::string(reading.name == "band" ? "The paper's reading" : "The other reading") + ": " +
                reading.label + "\n\n" + table.str() + "\nAt dM = 3, what each law asks of the rotors:\n\n" +
                EffortTable(effort, kFour, "the run's samples") + "\n" + figures;
  }
  page_ << "## Case 3: piecewise references, random disturbance\n\n"
        << "Piecewise references (levels at 0, 1, 5 and 9 s: our choice, the paper gives only their shape), "
           "and on each axis a random disturbance bounded by dM = 0.3 or 3 rad/s^2 (and, for each law's floor, none: dM = 0) (`diagrams/paper/case3_*.yaml`, "
           "12 s). The paper adds \"random noise with a covariance of 0.01 and a mean of 0\" with \"amplitude\" "
           "dM in [-0.3, 0.3] and [-3, 3]. Our reading: Gaussian noise of mean 0 and standard deviation "
           "dM/3 (so variance 0.01 at dM = 0.3, and three standard deviations are the bound), clipped to "
           "[-dM, dM], and band-limited by a first-order low-pass at 2 Hz (our choice: below the observers' "
           "bandwidths, 15 Hz and more, so that an observer can follow it, and above the loop's, so that "
           "the loop alone cannot). The first reading, uniform white noise in [-dM, dM] redrawn every 20 ms "
           "(variance dM^2/3: 0.03 and 3, so 3 and 300 times the paper's 0.01), is kept as a labelled variant (`--set "
           "white=1`): its 50 Hz content is beyond every observer's bandwidth, so there each z3 is nearly "
           "uncorrelated with f and the case measures noise amplification, not rejection. The tracking "
           "error is the RMS over the last 2 s of each level ([3, 5), [7, 9), [11, 12] s), where the "
           "disturbance, not the reference, moves it.\n\n"
        << sections;

}

// The claims of case 3, from its mean steady errors and estimate ratios.
void Reproduction::JudgeCase3() {
  auto& mean_err = case3_mean_err_;
  auto& est_ratio = case3_est_ratio_;
  const std::string band = "band ";
  Judge2("Case 3", "both the SMC-NESO and SMC-LESO can estimate and compensate for the disturbances",
         "At dM = 3 (the paper's reading): each observer's estimate error is at most half the disturbance, "
         "RMS(z3 - f) / RMS(f) <= 0.5, on every axis; the laws then subtract z3 / b by construction.",
         [&](const Controller& lead) {
           int passed = 0;
           std::string numbers = "RMS(z3 - f) / RMS(f) at dM = 3: ";
           for (const Controller* c : {&lead, &kNeso}) {
             for (int a = 0; a < 3; ++a) passed += est_ratio[band + "3"][c->id][a] <= 0.5;
             numbers += std::string(c == &kNeso ? ", " : "") + c->title + " " + Triple(est_ratio[band + "3"][c->id], 3);
           }
           numbers += "; the white reading: " + lead.title + " " + Triple(est_ratio["white 3"][lead.id], 3) + ", " +
                      kNeso.title + " " + Triple(est_ratio["white 3"][kNeso.id], 3);
           return FromCount(passed, 6, numbers);
         });
  auto pair_text = [&](const std::string& reading, const std::string& dm, const Controller& lead) {
    return lead.title + " " + Fixed(mean_err[reading + " " + dm + " " + lead.id], 4) + ", SMC-NESO " +
           Fixed(mean_err[reading + " " + dm + " " + kNeso.id], 4) + " deg";
  };
  // At one level, whether the lead (or SMC-NESO) has the lesser mean steady error.
  auto at_level = [&](const std::string& dm, bool lead_wins, const Controller& lead) {
    const double l = mean_err["band " + dm + " " + lead.id], n = mean_err["band " + dm + " " + kNeso.id];
    Verdict v = FromCount(lead_wins ? l < n : n < l, 1,
                          "mean steady RMS error: " + pair_text("band", dm, lead) +
                              "; the white reading: " + pair_text("white", dm, lead));
    v.reason.clear();
    return v;
  };
  Judge2("Case 3", "when the amplitude of the disturbance dM in [-3, 3], the ability of antidisturbance of LESO is stronger than that of NESO",
         "At dM = 3, the lead's mean steady RMS error (over the axes) below SMC-NESO's.",
         [&](const Controller& lead) { return at_level("3", true, lead); });
  Judge2("Case 3", "when the disturbance is small, i.e., dM in [-0.3, 0.3], NESO has a better performance than LESO",
         "At dM = 0.3, SMC-NESO's mean steady RMS error below the lead's.",
         [&](const Controller& lead) { return at_level("0.3", false, lead); });
  Judge2("Case 3", "the tracking performance of LESO hardly changes along with the amplitude of the disturbance",
         "Our threshold: the lead's mean steady RMS error grows at most 2 times when dM grows 10 times.",
         [&](const Controller& lead) {
           auto growth = [&](const std::string& reading, const Controller& c) {
             return mean_err[reading + " 3 " + c.id] / mean_err[reading + " 0.3 " + c.id];
           };
           Verdict v = FromCount(growth("band", lead) <= 2.0, 1,
                                 "error at dM = 3 over error at dM = 0.3: " + lead.title + " " +
                                     Fixed(growth("band", lead), 2) + ", SMC-NESO " + Fixed(growth("band", kNeso), 2) +
                                     "; the white reading: " + Fixed(growth("white", lead), 2) + " and " +
                                     Fixed(growth("white", kNeso), 2) + "; with no disturbance (dM = 0) the error is " +
                                     Fixed(mean_err["band 0 " + lead.id], 4) + " deg for " + lead.title + " and " +
                                     Fixed(mean_err["band 0 " + kNeso.id], 4) + " for SMC-NESO: its floor");
           v.reason.clear();
           return v;
         });
}

// ---------------------------------------------------------------------------
// The boundary layer of the sat law.

void Reproduction::BoundaryLayer() {
  const std::map<std::string, double> g = TunedValues(Tuned(kSat));
  const double b[3] = {1 / 0.094, 1 / 0.094, 1 / 0.086};
  const double eta = g.at("ctrl.eta"), phi = g.at("ctrl.phi");
  PerAxis tuned_ratio{};
  for (int a = 0; a < 3; ++a) tuned_ratio[a] = b[a] * eta * kLawPeriod / phi;
  Table table({"b eta Ts / phi (roll)", "phi (rad/s)", "chatter 5-10 s, r/p/y (N m)", "ITAE r/p/y"});
  const CsvTable sign = ReadCsv(Out("case1_" + kSign.id + ".csv"));
  const LawEffort sign_effort = MeasureEffort(sign, 5, 10);
  std::vector<std::pair<double, double>> measured;  // ratio (roll), chatter of the worst axis
  for (double ratio : {0.25, 0.5, 0.9, 1.5, 1.9, 2.1, 2.5, 4.0}) {
    // phi per axis so that b eta Ts / phi = ratio on the roll axis
    // (pitch has the same b, yaw's is 9 % larger).
    const double p = b[0] * eta * kLawPeriod / ratio;
    std::ostringstream set;
    set.precision(17);
    set << "ctrl.phi=" << p;
    const CsvTable t = Run("case1", kSat, {set.str()}, "boundary_layer_" + Fixed(ratio, 2) + ".csv");
    const LawEffort e = MeasureEffort(t, 5, 10);
    PerAxis itae{};
    for (int a = 0; a < 3; ++a) itae[a] = Itae(t.data[0], TrackingError(t, a));
    table.Row({Fixed(ratio, 2), Num(p, 4), Triple(e.chatter, 4), Triple(itae, 4)});
    measured.push_back({ratio, *std::max_element(e.chatter.begin(), e.chatter.end())});
    if (ratio == 0.5 || ratio == 2.5) {
      TestFile test("paper_boundary_layer_" + Fixed(ratio, 1).replace(1, 1, "_"),
                    "SMC-LESO (sat) on case 1 with b eta Ts / phi = " + Fixed(ratio, 1) + " on roll: its chatter",
                    "case1_smc_leso.yaml", TestOverlays(kSat), {set.str()});
      for (int a = 0; a < 3; ++a)
        test.Metric("ctrl.u[" + std::to_string(a) + "]", "chatter", "", 5, 10, e.chatter[a], 0.1, kLawPeriod);
      Test(test);
    }
  }
  // Smooth: the worst axis chatters less than 10 times as much as at the
  // smallest ratio. The largest smooth ratio below the first that is not.
  const double floor = measured.front().second;
  double smooth_upto = 0, smooth_chatter = 0, rough_from = NAN, rough_chatter = NAN;
  for (const auto& [ratio, chatter] : measured) {
    if (chatter < 10 * floor && std::isnan(rough_from)) {
      smooth_upto = ratio;
      smooth_chatter = std::max(smooth_chatter, chatter);
    } else if (std::isnan(rough_from)) {
      rough_from = ratio;
      rough_chatter = chatter;
    }
  }
  page_ << "## The boundary layer: when sat stops chattering\n\n"
        << "Inside the layer abs(s) < phi the sat law is linear, u = u_eq - (eta / phi) s, and the law holds "
           "u over each sample Ts, so from one sample to the next s moves by about -b (eta / phi) Ts s: "
           "s_(k+1) = (1 - b eta Ts / phi) s_k. With b eta Ts / phi < 1, s decays without changing sign and "
           "the torque is smooth; between 1 and 2 it alternates sign every sample while it decays; above "
           "2 it grows until it leaves the layer, and the law is sign(s) again, chattering by +-eta. The "
           "tuned gains give b eta Ts / phi = "
        << Triple(tuned_ratio, 3) << " (roll/pitch/yaw; eta = " << Num(eta, 4) << " N m, phi = " << Num(phi, 4)
        << " rad/s). Measured on Case 1 with the tuned k, eta and omega_o and phi chosen for the ratio on roll "
           "(`boundary_layer_*.csv`), the steady chatter over 5-10 s:\n\n"
        << table.str() << "\n"
        << "The sign law's steady chatter on the same case is " << Triple(sign_effort.chatter, 4)
        << " N m. The sat law stays smooth up to a ratio of " << Num(smooth_upto, 3)
        << " on roll (its worst axis chatters at most " << Num(smooth_chatter, 3) << " N m) and chatters from "
        << Num(rough_from, 3) << " (" << Num(rough_chatter, 3)
        << " N m on its worst axis), where yaw's ratio is already " << Num(rough_from * b[2] / b[0], 3)
        << " (its b is " << Fixed(100 * (b[2] / b[0] - 1), 0)
        << " % higher) and the axes share the rotors; the derivation also leaves out the observer. So the "
           "condition to keep: b eta Ts / phi below 1 on every axis, where s does not even alternate in "
           "sign while it decays; the tuned gains keep it.\n\n";
}

// ---------------------------------------------------------------------------
// The experiments.

// The drag model of the experiment diagrams: angular acceleration of a
// wind v on an axis of inertia I.
double DragDisturbance(double v, double inertia) { return 1.225 * 0.1 * 0.05 / 2 * v * v / inertia; }

void Reproduction::Experiment1() {
  Table table({"controller", "AME (deg)", "STD (deg)", "RMS (deg)", "RMS^2 - AME^2 - STD^2 (deg^2)"});
  std::map<std::string, ErrorStats> st;
  std::vector<std::pair<std::string, std::vector<double>>> roll;
  std::vector<double> time;
  for (const Controller* c : kFour) {
    const CsvTable t = Run("exp1", *c, {}, "exp1_" + c->id + ".csv");
    time = t.data[0];
    const std::vector<double> e = TrackingError(t, 0);
    const ErrorStats s = WindowStats(t.data[0], e, 10, 20);
    st[c->id] = s;
    const double a = s.ame / kDeg, d = s.std / kDeg, r = s.rms / kDeg;
    table.Row({c->title, Fixed(a, 4), Fixed(d, 4), Fixed(r, 4), Num(r * r - a * a - d * d, 2)});
    if (roll.empty()) roll.push_back({"roll reference", Col(t, "ref.y[0]")});
    roll.push_back({"roll " + c->title, Col(t, "plant.angles[0]")});
    roll.push_back({"error " + c->title, e});
    TestFile test("paper_exp1_" + c->id, "Experiment analogue 1, " + c->title + ": AME, STD and RMS of the roll error over [10, 20] s",
                  "exp1_" + c->diagram + ".yaml", TestOverlays(*c));
    test.MetricMax("plant.angles[0]", "ame", "ref.y[0]", 10, 20, s.ame * 1.5 + 1e-6);
    test.Metric("plant.angles[0]", "std", "ref.y[0]", 10, 20, s.std, 0.05);
    test.Metric("plant.angles[0]", "rms", "ref.y[0]", 10, 20, s.rms, 0.05);
    Test(test);
  }
  WriteColumns(Out("exp1_roll.csv"), "t", time, roll);
  std::vector<PlotPanel> panels = {{{"roll reference"}, "roll (deg)", {}}, {{}, "roll error (deg)", {}}};
  for (const Controller* c : kFour) {
    panels[0].signals.push_back("roll " + c->title);
    panels[1].signals.push_back("error " + c->title);
  }
  const std::string fig = Figure("exp1_roll", Out("exp1_roll.csv"), panels,
                                 "Experiment analogue 1: a 60 deg roll step in a 2.75 m/s wind", "deg");
  // The paper's Table 2, as printed (AME / STD / RMS, deg).
  struct Printed {
    const Controller* c;
    double ame, std, rms;
  };
  const Printed paper[3] = {{&kSign, 0.62, 0.38, 0.33}, {&kNeso, 0.89, 0.64, 0.71}, {&kLadrc, 0.70, 0.33, 0.49}};
  Table printed({"controller", "AME (deg)", "STD (deg)", "RMS (deg)", "RMS^2 - AME^2 - STD^2 (deg^2)"});
  for (const Printed& p : paper)
    printed.Row({p.c->title, Fixed(p.ame, 2), Fixed(p.std, 2), Fixed(p.rms, 2),
                 Fixed(p.rms * p.rms - p.ame * p.ame - p.std * p.std, 3)});
  page_ << "## Experiment analogue 1 (the paper's Table 2)\n\n"
        << "The paper's Table 2 is a flight: a roll step of 60 deg in a 2.75 m/s wind. Ours "
           "(`diagrams/paper/exp1_*.yaml`, 20 s) steps roll by 60 deg at t = 0 with pitch and yaw held at 0, "
           "in a steady 2.75 m/s wind on roll through the drag model of experiment 2 below (" << Num(DragDisturbance(2.75, 0.094), 3)
        << " rad/s^2) and the gust of eq. 2; steady state is [10, 20] s. The paper's Table 2 as printed:\n\n"
        << printed.str() << "\n"
        << "Two things in it cannot both be one error signal's statistics: RMS^2 = AME^2 + STD^2 for any "
           "signal, so RMS >= AME, yet SMC-LESO's RMS is 0.33 < its AME 0.62 (and LADRC's 0.49 < 0.70); and "
           "LADRC, not SMC-LESO, has the least STD (0.33 < 0.38). Only the orderings are compared. Ours:\n\n"
        << table.str() << "\n" << fig << "\n";

  auto leads_order = [&](const Controller& lead, auto get) {
    std::vector<const Controller*> v = {&lead, &kNeso, &kLadrc};
    std::sort(v.begin(), v.end(), [&](auto* x, auto* y) { return get(st[x->id]) < get(st[y->id]); });
    std::string s;
    for (auto* c : v) s += (s.empty() ? "" : " < ") + c->title + " " + Fixed(get(st[c->id]) / kDeg, 4);
    return std::make_pair(v.front(), s);
  };
  Judge2("Table 2", "the AME value of SMC-LESO is 69.6% and 88.6% compared to those of SMC-NESO and LADRC",
         "On our analogue: the lead's AME below both rivals' (ratios under 100 %), the ratios next to the "
         "paper's.",
         [&](const Controller& lead) {
           const double r1 = st[lead.id].ame / st[kNeso.id].ame, r2 = st[lead.id].ame / st[kLadrc.id].ame;
           return FromCount((r1 < 1) + (r2 < 1), 2,
                            "ours: " + Fixed(100 * r1, 1) + " % and " + Fixed(100 * r2, 1) + " % (AME " +
                                Fixed(st[lead.id].ame / kDeg, 4) + ", " + Fixed(st[kNeso.id].ame / kDeg, 4) + ", " +
                                Fixed(st[kLadrc.id].ame / kDeg, 4) + " deg)");
         });
  Judge2("Table 2", "SMC-LESO 0.62 / 0.38 / 0.33, SMC-NESO 0.89 / 0.64 / 0.71, LADRC 0.70 / 0.33 / 0.49 (AME / STD / RMS)",
         "The paper's orderings on our analogue: the least AME and the least RMS are SMC-LESO's, the least "
         "STD LADRC's.",
         [&](const Controller& lead) {
           const auto ame = leads_order(lead, [](const ErrorStats& s) { return s.ame; });
           const auto sd = leads_order(lead, [](const ErrorStats& s) { return s.std; });
           const auto rms = leads_order(lead, [](const ErrorStats& s) { return s.rms; });
           const int passed = (ame.first == &lead) + (sd.first == &kLadrc) + (rms.first == &lead);
           return FromCount(passed, 3, "AME " + ame.second + "; STD " + sd.second + "; RMS " + rms.second + " deg");
         });
}

void Reproduction::Experiment2() {
  struct Stage {
    int axis;
    double gust, end, wind;
  };
  const Stage stages[3] = {{0, 46, 55, 1.25}, {2, 82, 88, 2.75}, {1, 307, 340, 3.5}};
  const double inertia[3] = {0.094, 0.094, 0.086};
  Table table({"controller", "roll: peak error after the 46 s gust (deg)", "yaw: after the 82 s gust",
               "pitch: after the 307 s gust", "RMS error of all axes over 340 s (deg)"});
  std::vector<std::pair<std::string, std::vector<double>>> att;
  std::vector<double> time;
  for (const Controller* c : kFour) {
    const CsvTable t = Run("exp2", *c, {}, "exp2_" + c->id + ".csv");
    time = t.data[0];
    double sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      const ErrorStats s = WindowStats(time, TrackingError(t, a), 0, 340);
      sum += s.rms * s.rms;
    }
    std::vector<std::string> row = {c->title};
    TestFile test("paper_exp2_" + c->id, "Experiment analogue 2, " + c->title + ": the error through each gust",
                  "exp2_" + c->diagram + ".yaml", TestOverlays(*c));
    for (const Stage& s : stages) {
      const std::vector<double> e = TrackingError(t, s.axis);
      row.push_back(Fixed(MaxAbsOver(time, e, s.gust, s.end) / kDeg, 3));
      const std::string i = "[" + std::to_string(s.axis) + "]";
      const double to = s.end == 340 ? 340 : s.end - 0.01;
      test.Comment(std::string(kAxes[s.axis]) + ": from the gust at " + Num(s.gust) + " s to the end of the stage");
      test.Metric("plant.angles" + i, "rms", "ref.y" + i, s.gust, to, WindowStats(time, e, s.gust, to).rms, 0.1);
    }
    Test(test);
    row.push_back(Fixed(std::sqrt(sum / 3.0) / kDeg, 3));
    table.Row(row);
    for (int a = 0; a < 3; ++a) {
      const std::string i = "[" + std::to_string(a) + "]";
      if (c == &kSign) att.push_back({std::string(kAxes[a]) + " reference", Col(t, "ref.y" + i)});
      att.push_back({std::string(kAxes[a]) + " " + c->title, Col(t, "plant.angles" + i)});
    }
  }
  WriteColumns(Out("exp2_attitudes.csv"), "t", time, att);
  std::vector<std::string> names = Titles(kFour);
  names.insert(names.begin(), "reference");
  const std::string fig = Figure("exp2_attitudes", Out("exp2_attitudes.csv"), AxisPanels(names, "deg"),
                                 "Experiment analogue 2: the three-stage flight, 340 s", "deg");
  std::string gusts;
  for (const Stage& s : stages)
    gusts += (gusts.empty() ? "" : ", ") + Num(s.wind) + " m/s on " + kAxes[s.axis] + " at " + Num(s.gust) + " s (" +
             Num(DragDisturbance(s.wind, inertia[s.axis]), 3) + " rad/s^2)";
  page_ << "## Experiment analogue 2: the three-stage flight\n\n"
        << "340 s (`diagrams/paper/exp2_*.yaml`): roll works in [35, 55] s, yaw in [80, 88] s and pitch in "
           "[300, 340] s (a 20 deg command on that axis). The paper's gusts are wind speeds of 1.25, 2.75 "
           "and 3.5 m/s; we map them, one a stage (our choice of the mapping), to steps of disturbance "
           "through a drag model, our choice with its numbers stated: the wind's drag F = rho C_D A v^2 / 2 "
           "(rho = 1.225 kg/m^3, C_D A = 0.1 m^2) acts 0.05 m above the centre of mass, so the axis it tilts "
           "gets F 0.05 / I: "
        << gusts
        << ", over the wind gust of eq. 2 (whose standard deviation, 0.63 rad/s^2, is larger). The peak "
           "error is the largest abs(error) of the gusted axis from the gust to the end of its stage. The "
           "flight's magnitudes (0.3-0.9 deg) cannot be compared with these: the vehicle had sensor noise, "
           "actuator dynamics and a wind this model does not have.\n\n"
        << table.str() << "\n" << fig << "\n";
}

// ---------------------------------------------------------------------------

void Reproduction::WritePage() {
  // The claims that rest on several cases.
  Judge2("Abstract", "the LESO will estimate and compensate for the lumped disturbances",
         "The lead's LESO estimate error at most half the disturbance, RMS(z3 - f) / RMS(f) <= 0.5, on every "
         "axis in Case 1 and in Case 3 at dM = 3 (the paper's reading); the law subtracts z3 / b.",
         [&](const Controller& lead) {
           int passed = 0;
           for (int a = 0; a < 3; ++a)
             passed += (case1_estimate_ratio_[lead.id][a] <= 0.5) + (case3_estimate_ratio_[lead.id][a] <= 0.5);
           return FromCount(passed, 6,
                            "RMS(z3 - f) / RMS(f): Case 1 " + Triple(case1_estimate_ratio_[lead.id], 3) +
                                ", Case 3 at dM = 3 " + Triple(case3_estimate_ratio_[lead.id], 3));
         });
  Judge2("Introduction",
         "SMC on a disturbance observer needs a smaller switching gain, so it chatters less",
         "The lead's chatter (mean abs(u_k - u_(k-1)) per sample over Case 1) no larger than that of the laws "
         "without a switching term, each axis against each rival.",
         [&](const Controller& lead) {
           ByController chatter;
           for (const Controller* c : {&lead, &kNeso, &kLadrc}) chatter[c->id] = case1_effort_[c->id].chatter;
           return Combine({Compare(chatter, lead, kRivals, 4, "chatter N m")});
         },
         /* paraphrase = */ true);

  const int sign = claims_.Holding(false), sat = claims_.Holding(true), n = claims_.size();
  std::ostringstream out;
  out << "# Reproducing the paper: SMC-LESO against SMC-NESO and LADRC\n\n"
      << "The paper: \"Sliding Mode Control Based on Linear Extended State Observer for Attitude Tracking "
         "of a Quadrotor UAV\". This page is written by `make paper` (`examples/paper/reproduce.cc`); every "
         "number and verdict on it comes from the runs it made, and only the paper's words and printed "
         "numbers are typed in. Do not edit it by hand: run `make paper TUNE=0` (the shipped tuned gains) "
         "or `make paper` (tune afresh first, five seeds a controller).\n\n"
      << "- gains: "
      << (o_.tune ? "tuned in this run by the ABC search (`diagrams/tuning/*.tune.yaml`), seeds 1-5, the best kept"
                  : "the shipped tuned gains, `diagrams/tuned/*.params.yaml` (the best of seeds 1-5)")
      << "\n- runs: " << runs_ << " simulations (`make paper` prints its wall time)\n"
      << "- controllers: the paper's three, and SMC-LESO (sat), the same law with the boundary layer "
         "sat(s / phi) in place of sign(s) (`diagrams/paper/smc_leso_sat.params.yaml`), tuned by the same "
         "procedure with phi tuned too\n\n"
      << "## The claims\n\n"
      << "Each claim is quoted from the paper and judged twice: with SMC-LESO as the paper writes it "
         "(sign(s)), and with the sat law in its place. \"Partly\" counts the comparisons won. The numbers "
         "are under [Details](#details).\n\n"
      << claims_.Summary() << "\n"
      << "**Conclusion.** Of " << n << " claims, " << sign << " hold wholly for the paper's sign law and " << sat
      << " for the sat law. " << conclusion_.str() << "\n\n"
      << "## Our choices\n\n"
      << "What the paper does not give, and we chose (each is labelled where it is used):\n\n"
      << "| setup | our choice | why |\n|:---|:---|:---|\n"
      << "| tuning objective weights | w1 = 1, w2 = 0.01 on eq. 29, over Case 1 | the paper gives no weights; a small w2 keeps the torque bounded |\n"
      << "| search bounds | `diagrams/tuning/*.tune.yaml`, observer bandwidths up to 400 rad/s | wide enough that only the observers sit on a bound (see Tuning) |\n"
      << "| Case 2 references | sines of 30, 30, 45 deg at 0.2, 0.25, 0.1 Hz | not given; within the rotors' reach, different per axis |\n"
      << "| Case 3 levels | 0 -> (20, -20, 30) deg at 1 s -> (-20, 20, -30) at 5 s -> (10, 0, 0) at 9 s | not given |\n"
      << "| Case 3 noise | Gaussian, std dM/3, clipped to dM, 2 Hz first-order band | the paper's covariance and bound; a band observers can follow |\n"
      << "| wind to disturbance | drag rho C_D A v^2 / 2, C_D A = 0.1 m^2, 0.05 m above the centre of mass | the paper gives wind speeds only |\n"
      << "| Experiment 2 mapping | 1.25, 2.75, 3.5 m/s on the roll, yaw, pitch stages | one speed a stage, in order |\n\n"
      << "## The model's own limits\n\n"
      << "- The 115 deg yaw step of Case 1 breaks the paper's assumption abs(psi) < pi/2 (90 deg), under "
         "which its model and laws are derived; the laws are run past it anyway, as the paper's case is.\n"
      << "- The -86 deg pitch step ends 4 deg from the Euler-angle singularity at -90 deg, where the map "
         "from body rates to Euler-angle rates (which the model leaves out) is singular: the model does not "
         "notice it, a vehicle would.\n"
      << "- The plant, eq. 1, treats the Euler-angle rates as the body rates; that holds near level "
         "attitude only, so at these angles its couplings are not a rigid body's, and the results are the "
         "model's, not a quadrotor's.\n\n"
      << page_.str() << "## Details\n\n" << claims_.Details();
  WriteFileAtomically(o_.results, out.str());
}

int Reproduction::Main() {
  const auto start = std::chrono::steady_clock::now();
  if (o_.tune) Tune();
  Tuning();
  Case1();
  Case2();
  JudgeCase2();
  Case3();
  JudgeCase3();
  BoundaryLayer();
  Experiment1();
  Experiment2();
  {
    // Which law wins, and why, from the verdicts.
    const double eta_sign = TunedValues(Tuned(kSign)).at("ctrl.eta");
    const double eta_sat = TunedValues(Tuned(kSat)).at("ctrl.eta");
    const LawEffort& e_sign = case1_effort_[kSign.id];
    const LawEffort& e_sat = case1_effort_[kSat.id];
    conclusion_ << "Against SMC-NESO and LADRC, with the sign law: " << Winners(kSign)
                << ". With the sat law in SMC-LESO's place: " << Winners(kSat)
                << ". Why: tuned by the same search, the sign law settles at eta = " << Num(eta_sign, 3)
                << " N m and still clamps a rotor at " << Fixed(100.0 * e_sign.clamped / e_sign.hits, 0)
                << " % of Case 1's samples; the sat law at eta = " << Num(eta_sat, 3) << " N m, at "
                << Fixed(100.0 * e_sat.clamped / e_sat.hits, 0)
                << " %. With sign(s) the discrete law cannot stay on the surface: each 20 ms sample pushes s "
                   "across it by about b eta Ts, so the torque chatters by up to 2 eta, and a tuner that "
                   "charges the tracking error keeps eta (and with it the reaching speed) small. With "
                   "sat(s / phi) the law is linear inside the layer, so the tuner can raise eta and k for a "
                   "fast reaching phase without chatter, as long as b eta Ts / phi stays below 1 (the "
                   "boundary-layer section measures where it chatters again).";
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WritePage();
  // The wall time goes to the console, not into the committed page, so
  // that a rerun that changes nothing leaves the tree clean.
  std::cout << "wrote " << o_.results << " (" << runs_ << " runs, " << Fixed(seconds, 1) << " s on "
            << std::thread::hardware_concurrency() << " cores, " << o_.threads << " threads"
            << (o_.tune ? ", tuning " + Fixed(tune_seconds_, 1) + " s" : std::string()) << "); CSVs and figures in "
            << o_.out << (o_.tests.empty() ? "" : "; test files in " + o_.tests) << "\n";
  return 0;
}

}  // namespace
}  // namespace blockflow::paper

int main(int argc, char** argv) {
  blockflow::paper::Options o;
  CLI::App app{"Reproduce the paper's cases and write docs/RESULTS.md"};
  app.add_option("--root", o.root, "the source tree (diagrams/, docs/)");
  app.add_option("--out", o.out, "where the CSVs and figures go");
  app.add_option("--results", o.results, "the results page to write");
  app.add_option("--figures", o.figures, "where the page's figures are copied");
  app.add_option("--tests", o.tests,
                 "also write the diagram tests of the page's figures to this folder (diagrams/tests), and "
                 "the case 2 table of tests/diagrams/paper_case2_test.cc");
  app.add_flag("--tune", o.tune, "tune the four controllers first, five seeds each (else use diagrams/tuned)");
  app.add_option("--threads", o.threads, "worker threads (default: all cores)");
  CLI11_PARSE(app, argc, argv);
  try {
    return blockflow::paper::Reproduction(o).Main();
  } catch (const blockflow::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
