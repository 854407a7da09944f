// The paper's reproduction, `make paper`: cases 1-3 and the two experiment
// analogues of diagrams/paper/, run with the tuned gains (or tuned afresh
// with --tune), written as CSVs and figures under --out, and the results
// page (docs/RESULTS.md) with every table and every claim's verdict
// computed from those runs. Nothing on the page is typed in by hand.
//
//   paper_reproduce --root . --out out/paper --results docs/RESULTS.md
//                   --figures docs/paper [--tune] [--threads N]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "blockflow/blocks/register.h"
#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/load/loader.h"
#include "blockflow/engine/log_sink.h"
#include "blockflow/engine/study/metrics.h"
#include "blockflow/engine/tools/plot.h"
#include "blockflow/engine/simulator.h"
#include "blockflow/engine/study/sweep.h"
#include "blockflow/engine/study/tune.h"

namespace blockflow::paper {
namespace {

namespace fs = std::filesystem;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
const char* const kAxes[3] = {"roll", "pitch", "yaw"};

struct Controller {
  std::string id;        // diagram suffix and tuned file stem
  std::string title;     // SMC-LESO
  std::string observer;  // LESO or NESO
};
const std::vector<Controller> kControllers = {
    {"smc_leso", "SMC-LESO", "LESO"}, {"smc_neso", "SMC-NESO", "NESO"}, {"ladrc", "LADRC", "LESO"}};

struct Options {
  std::string root = ".";
  std::string out = "out/paper";
  std::string results = "docs/RESULTS.md";
  std::string figures = "docs/paper";
  bool tune = false;
  int threads = 0;
};

// ---------------------------------------------------------------------------
// Runs and columns.

class Reproduction {
 public:
  explicit Reproduction(Options o) : o_(std::move(o)), registry_(BuiltinBlockRegistry()) {
    if (o_.threads <= 0) o_.threads = std::max(1u, std::thread::hardware_concurrency());
    fs::create_directories(o_.out);
    fs::create_directories(o_.figures);
    tuned_dir_ = Path("diagrams/tuned");
    history_dir_ = Path("docs/tuned");
  }

  int Main();

 private:
  std::string Path(const std::string& relative) const { return (fs::path(o_.root) / relative).string(); }
  std::string Out(const std::string& name) const { return (fs::path(o_.out) / name).string(); }
  std::string Tuned(const Controller& c) const {
    return (fs::path(tuned_dir_) / (c.id + ".params.yaml")).string();
  }

  // Runs a paper diagram with the tuned gains (and `sets`), writes its log
  // to out/<csv>, and reads it back: what the page reports is what the CSV
  // holds.
  CsvTable Run(const std::string& diagram, const Controller& c, const std::vector<std::string>& sets,
               const std::string& csv) {
    LoadOptions load;
    load.overlay_files = {Tuned(c)};
    load.sets = sets;
    LoadedDiagram loaded = LoadDiagram(Path("diagrams/paper/" + diagram), registry_, load);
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
  void Case1();
  void Case2();
  void Case3();
  void Experiment1();
  void Experiment2();
  void WritePage();

  // A figure of stacked panels from one CSV; written under --out and copied
  // to --figures, where the page links it. Returns the Markdown image.
  std::string Figure(const std::string& name, const std::string& csv, const std::vector<PlotPanel>& panels,
                     const std::string& title, const std::string& unit = "",
                     const std::string& xlabel = "t (s)");

  // Claims, each with its verdict and the numbers behind it.
  void Claim(const std::string& text, bool holds, const std::string& numbers) {
    claims_ << "| " << text << " | " << (holds ? "**holds**" : "**does not hold**") << " | " << numbers
            << " |\n";
  }

  Options o_;
  BlockRegistry registry_;
  std::string tuned_dir_, history_dir_;
  std::ostringstream page_;    // the cases, in order
  std::ostringstream claims_;  // the claims table's rows
  int runs_ = 0;
  double tune_seconds_ = 0.0;
};

std::vector<double> Col(const CsvTable& t, const std::string& name) {
  const int c = t.Find(name);
  if (c < 0) throw std::runtime_error("no column '" + name + "' in a paper run");
  return t.data[c];
}

std::vector<double> Minus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size());
  for (size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

// angle - reference of one axis, in rad.
std::vector<double> TrackingError(const CsvTable& t, int axis) {
  const std::string i = "[" + std::to_string(axis) + "]";
  return Minus(Col(t, "plant.angles" + i), Col(t, "ref.y" + i));
}

// The observer's disturbance estimate z3 minus the true lumped disturbance.
std::vector<double> EstimateError(const CsvTable& t, int axis) {
  return Minus(Col(t, "observer.z[" + std::to_string(3 * axis + 2) + "]"),
               Col(t, "lumped.y[" + std::to_string(axis) + "]"));
}

// The paper's eq. 29 with w1 = 1, w2 = 0 on one axis: integral of t |e| by
// the trapezoidal rule over the logged samples.
double Itae(const std::vector<double>& t, const std::vector<double>& e) {
  double j = 0.0;
  for (size_t i = 1; i < t.size(); ++i)
    j += 0.5 * (t[i] - t[i - 1]) * (t[i] * std::fabs(e[i]) + t[i - 1] * std::fabs(e[i - 1]));
  return j;
}

// RMS over the union of windows [a, b) (the last one closed).
double RmsOver(const std::vector<double>& t, const std::vector<double>& e,
               const std::vector<std::pair<double, double>>& windows) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    for (size_t w = 0; w < windows.size(); ++w) {
      const bool last = w + 1 == windows.size();
      if (t[i] >= windows[w].first - 1e-12 && (t[i] < windows[w].second - 1e-12 || (last && t[i] <= windows[w].second + 1e-12))) {
        sum += e[i] * e[i];
        ++n;
        break;
      }
    }
  }
  if (n == 0) throw std::runtime_error("an empty window");
  return std::sqrt(sum / static_cast<double>(n));
}

// Over [a, b): the stage's reference changes at b.
double MaxAbsOver(const std::vector<double>& t, const std::vector<double>& e, double a, double b) {
  double m = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= a - 1e-12 && t[i] < b - 1e-12) m = std::max(m, std::fabs(e[i]));
  return m;
}

std::string Num(double v, int digits = 3) {
  if (std::isnan(v)) return "n/a";
  std::ostringstream os;
  os << std::setprecision(digits) << std::defaultfloat << v;
  return os.str();
}

std::string Fixed(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << v;
  return os.str();
}

// A Markdown table.
class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void Row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  std::string str() const {
    std::ostringstream os;
    auto line = [&](const std::vector<std::string>& cells) {
      os << "|";
      for (const std::string& c : cells) os << " " << c << " |";
      os << "\n";
    };
    line(header_);
    os << "|";
    for (size_t i = 0; i < header_.size(); ++i) os << (i == 0 ? ":---|" : "---:|");
    os << "\n";
    for (const auto& r : rows_) line(r);
    return os.str();
  }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// Writes columns that share a first column (time, cycle or run) as a CSV
// that `blockflow plot` reads.
void WriteColumns(const std::string& path, const std::string& x_name, const std::vector<double>& x,
                  const std::vector<std::pair<std::string, std::vector<double>>>& columns) {
  std::ofstream out(path);
  out.precision(17);
  out << x_name;
  for (const auto& [name, v] : columns) out << "," << name;
  out << "\n";
  for (size_t i = 0; i < x.size(); ++i) {
    out << x[i];
    for (const auto& [name, v] : columns) out << "," << v[i];
    out << "\n";
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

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

// ---------------------------------------------------------------------------

void Reproduction::Tune() {
  const auto start = std::chrono::steady_clock::now();
  const std::string dir = Out("tune");
  for (const Controller& c : kControllers) {
    TuneSpec spec = LoadTuneSpec(Path("diagrams/tuning/" + c.id + ".tune.yaml"));
    TuneOutcome outcome = RunTune(spec, registry_, o_.threads, false);
    WriteTuneOutputs(spec, outcome, registry_, dir);
    std::cerr << "tuned " << c.title << ": " << outcome.before << " -> " << outcome.abc.best_cost << " in "
              << outcome.abc.evaluations << " evaluations\n";
  }
  tuned_dir_ = dir;
  history_dir_ = dir;
  tune_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Reproduction::Case1() {
  const double targets[3] = {57 * kDeg, -86 * kDeg, 115 * kDeg};
  std::map<std::string, CsvTable> runs;
  for (const Controller& c : kControllers) runs[c.id] = Run("case1_" + c.id + ".yaml", c, {}, "case1_" + c.id + ".csv");

  Table table({"controller", "axis", "ITAE (rad s^2)", "rise 10-90 % (s)", "settling 2 % (s)", "overshoot (%)",
               "steady-state error AME 5-10 s (deg)", "disturbance estimate RMS error 1-10 s (rad/s^2)"});
  std::map<std::string, std::array<double, 3>> itae, settle, over, ss, est, f_rms;
  for (const Controller& c : kControllers) {
    const CsvTable& t = runs[c.id];
    const std::vector<double>& time = t.data[0];
    for (int a = 0; a < 3; ++a) {
      const std::vector<double> e = TrackingError(t, a);
      const StepInfo s = MeasureStep(time, Col(t, "plant.angles[" + std::to_string(a) + "]"), 0.0, targets[a], 0.0);
      itae[c.id][a] = Itae(time, e);
      settle[c.id][a] = s.settling_time;
      over[c.id][a] = s.overshoot_percent;
      ss[c.id][a] = WindowStats(time, e, 5, 10).ame / kDeg;
      est[c.id][a] = WindowStats(time, EstimateError(t, a), 1, 10).rms;
      f_rms[c.id][a] = WindowStats(time, Col(t, "lumped.y[" + std::to_string(a) + "]"), 1, 10).rms;
      table.Row({c.title, kAxes[a], Fixed(itae[c.id][a], 4), Fixed(s.rise_time, 3), Fixed(s.settling_time, 3),
                 Fixed(s.overshoot_percent, 2), Fixed(ss[c.id][a], 4),
                 Num(est[c.id][a]) + " (" + c.observer + "; true f: RMS " + Num(f_rms[c.id][a]) + ")"});
    }
  }

  // Figures: one CSV of combined columns each, as the paper's figures are.
  const std::vector<double>& time = runs["smc_leso"].data[0];
  std::vector<std::pair<std::string, std::vector<double>>> att, err, dist;
  for (int a = 0; a < 3; ++a) {
    const std::string ax = kAxes[a];
    att.push_back({ax + " reference", Col(runs["smc_leso"], "ref.y[" + std::to_string(a) + "]")});
    for (const Controller& c : kControllers) {
      att.push_back({ax + " " + c.title, Col(runs[c.id], "plant.angles[" + std::to_string(a) + "]")});
      err.push_back({ax + " " + c.title, TrackingError(runs[c.id], a)});
    }
    for (const Controller& c : {kControllers[0], kControllers[1]}) {
      dist.push_back({ax + " true f (" + c.title + " run)", Col(runs[c.id], "lumped.y[" + std::to_string(a) + "]")});
      dist.push_back({ax + " " + c.observer + " z3", Col(runs[c.id], "observer.z[" + std::to_string(3 * a + 2) + "]")});
    }
  }
  WriteColumns(Out("case1_attitudes.csv"), "t", time, att);
  WriteColumns(Out("case1_errors.csv"), "t", time, err);
  WriteColumns(Out("case1_disturbance.csv"), "t", time, dist);
  std::vector<std::string> names = {"reference"};
  for (const Controller& c : kControllers) names.push_back(c.title);
  const std::string fig5 = Figure("case1_attitudes", Out("case1_attitudes.csv"), AxisPanels(names, "deg"),
                                  "Case 1: attitudes against the references (paper Fig. 5)", "deg");
  names.erase(names.begin());
  const std::string fig6 = Figure("case1_errors", Out("case1_errors.csv"), AxisPanels(names, "deg"),
                                  "Case 1: tracking errors (paper Fig. 6)", "deg");
  const std::string fig4 =
      Figure("case1_disturbance", Out("case1_disturbance.csv"),
             AxisPanels({"true f (SMC-LESO run)", "LESO z3", "true f (SMC-NESO run)", "NESO z3"}, "rad/s^2"),
             "Case 1: the true lumped disturbance and the observers' estimates (paper Fig. 4)");
  // Fig. 7 from the tuning histories.
  std::vector<double> cycles;
  std::vector<std::pair<std::string, std::vector<double>>> best;
  std::map<std::string, std::pair<double, double>> before_after;
  std::map<std::string, double> late_gain;
  for (const Controller& c : kControllers) {
    CsvTable h = ReadCsv((fs::path(history_dir_) / (c.id + ".history.csv")).string());
    if (cycles.empty()) cycles = h.data[0];
    std::vector<double> b = Col(h, "best");
    b.resize(cycles.size(), b.back());
    before_after[c.id] = {b.front(), b.back()};
    const size_t k = b.size() > 10 ? b.size() - 11 : 0;
    late_gain[c.id] = (b[k] - b.back()) / b[k];
    best.push_back({c.title, b});
  }
  WriteColumns(Out("case1_abc.csv"), "cycle", cycles, best);
  PlotPanel abc_panel{{}, "best objective (eq. 29)", {}};
  for (const Controller& c : kControllers) abc_panel.signals.push_back(c.title);
  const std::string fig7 = Figure("case1_abc", Out("case1_abc.csv"), {abc_panel},
                                  "ABC convergence of the three controllers (paper Fig. 7)", "", "ABC cycle");

  page_ << "## Case 1: steps with the wind gust\n\n"
        << "Steps of 57, -86 and 115 deg at t = 0 from rest, the Gauss-Markov gust of eq. 2 on all three axes "
           "(`diagrams/paper/case1_*.yaml`, 10 s, the tuned gains). Rise, settling and overshoot as MATLAB's "
           "`stepinfo`; ITAE per axis with w1 = 1, w2 = 0; the true lumped disturbance is "
           "f = accel - b tau with the applied torque tau, the quantity z3 estimates.\n\n"
        << table.str() << "\n"
        << fig5 << "\n" << fig4 << "\n" << fig6 << "\n" << fig7 << "\n";

  // Claims.
  auto best_on_all = [&](const std::map<std::string, std::array<double, 3>>& m, const std::string& id) {
    for (int a = 0; a < 3; ++a)
      for (const Controller& c : kControllers)
        if (c.id != id && !(m.at(id)[a] < m.at(c.id)[a])) return false;
    return true;
  };
  auto per_axis = [&](const std::map<std::string, std::array<double, 3>>& m, int digits) {
    std::string s;
    for (const Controller& c : kControllers) {
      s += (s.empty() ? "" : "; ") + c.title + " ";
      for (int a = 0; a < 3; ++a) s += (a ? "/" : "") + Fixed(m.at(c.id)[a], digits);
    }
    return s + " (roll/pitch/yaw)";
  };
  Claim("Case 1: SMC-LESO tracks the steps with the least ITAE on every axis", best_on_all(itae, "smc_leso"),
        "ITAE " + per_axis(itae, 4));
  Claim("Case 1: SMC-LESO settles fastest (2 %) on every axis", best_on_all(settle, "smc_leso"),
        "settling s " + per_axis(settle, 3));
  Claim("Case 1: SMC-LESO has the least steady-state error on every axis", best_on_all(ss, "smc_leso"),
        "AME 5-10 s, deg: " + per_axis(ss, 4));
  {
    double worst_ratio = 0.0;
    for (int a = 0; a < 3; ++a) worst_ratio = std::max(worst_ratio, est["smc_leso"][a] / f_rms["smc_leso"][a]);
    bool better = true;
    for (int a = 0; a < 3; ++a) better = better && est["smc_leso"][a] < est["smc_neso"][a];
    Claim("Case 1 (Fig. 4): the LESO tracks the lumped disturbance, its error well below the disturbance itself",
          worst_ratio < 0.5,
          "RMS(z3 - f) / RMS(f), 1-10 s, at most " + Fixed(worst_ratio, 3) + " over the axes");
    Claim("Case 1 (Fig. 4): the LESO estimates the lumped disturbance better than the NESO", better,
          "RMS(z3 - f) " + per_axis(est, 3));
  }
  {
    bool converged = true;
    std::string numbers;
    for (const Controller& c : kControllers) {
      converged = converged && before_after[c.id].second < before_after[c.id].first && late_gain[c.id] < 0.02;
      numbers += (numbers.empty() ? "" : "; ") + c.title + " " + Fixed(before_after[c.id].first, 3) + " -> " +
                 Fixed(before_after[c.id].second, 3) + " (last 10 cycles: -" + Fixed(100 * late_gain[c.id], 2) + " %)";
    }
    Claim("Fig. 7: the ABC search lowers each controller's objective and levels off within its 30 cycles "
          "(under 2 % gained in the last 10)",
          converged, numbers);
  }
}

void Reproduction::Case2() {
  struct Agg {
    double mean, worst, std;
  };
  auto aggregate = [](const SweepOutcome& o, size_t metric) {
    std::vector<double> v;
    for (const SweepRun& r : o.runs)
      if (r.outcome.ok) v.push_back(r.outcome.values[metric]);
    if (v.size() != o.runs.size()) throw std::runtime_error("a case 2 run failed");
    const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    double var = 0.0;
    for (double x : v) var += (x - mean) * (x - mean);
    return Agg{mean, *std::max_element(v.begin(), v.end()), std::sqrt(var / static_cast<double>(v.size()))};
  };
  Table table({"controller", "axis", "RMS error mean (deg)", "worst", "std", "RMS torque mean (N m)", "worst", "std"});
  std::map<std::string, std::array<Agg, 3>> err, effort;
  std::map<std::string, CsvTable> one_run;
  std::map<std::string, std::vector<std::vector<double>>> per_run_error;  // [axis][run], deg
  size_t num_runs = 0;
  std::string inertia_of_run0;
  for (const Controller& c : kControllers) {
    SweepSpec spec = LoadSweepSpec(Path("diagrams/paper/case2_" + c.id + ".sweep.yaml"));
    spec.base.load.overlay_files = {Tuned(c)};
    SweepOutcome o = RunSweep(spec, registry_, o_.threads, 0, SIZE_MAX, false);
    runs_ += static_cast<int>(o.runs.size());
    num_runs = o.runs.size();
    WriteSweepSummary(o, Out("case2_" + c.id + ".summary.csv"));
    per_run_error[c.id].assign(3, {});
    for (int a = 0; a < 3; ++a) {
      err[c.id][a] = aggregate(o, a);
      effort[c.id][a] = aggregate(o, 3 + a);
      for (const SweepRun& r : o.runs) per_run_error[c.id][a].push_back(r.outcome.values[a] / kDeg);
      table.Row({c.title, kAxes[a], Fixed(err[c.id][a].mean / kDeg, 4), Fixed(err[c.id][a].worst / kDeg, 4),
                 Fixed(err[c.id][a].std / kDeg, 4), Fixed(effort[c.id][a].mean, 4), Fixed(effort[c.id][a].worst, 4),
                 Fixed(effort[c.id][a].std, 4)});
    }
    // Run 0 again, logged, for the time plots.
    const std::vector<double>& s = o.runs[0].values;
    std::ostringstream set;
    set.precision(17);
    set << "plant.inertia_scale=[" << s[0] << ", " << s[1] << ", " << s[2] << "]";
    inertia_of_run0 = Fixed(s[0], 3) + ", " + Fixed(s[1], 3) + ", " + Fixed(s[2], 3);
    one_run[c.id] = Run("case2_" + c.id + ".yaml", c, {set.str()}, "case2_" + c.id + "_run0.csv");
  }
  const std::vector<double>& time = one_run["smc_leso"].data[0];
  std::vector<std::pair<std::string, std::vector<double>>> att, torque, spread;
  for (int a = 0; a < 3; ++a) {
    const std::string ax = kAxes[a];
    const std::string i = "[" + std::to_string(a) + "]";
    att.push_back({ax + " reference", Col(one_run["smc_leso"], "ref.y" + i)});
    for (const Controller& c : kControllers) {
      att.push_back({ax + " " + c.title, Col(one_run[c.id], "plant.angles" + i)});
      torque.push_back({ax + " " + c.title, Col(one_run[c.id], "ctrl.u" + i)});
      spread.push_back({ax + " " + c.title, per_run_error[c.id][a]});
    }
  }
  WriteColumns(Out("case2_tracking.csv"), "t", time, att);
  WriteColumns(Out("case2_torques.csv"), "t", time, torque);
  std::vector<double> index(num_runs);
  std::iota(index.begin(), index.end(), 0.0);
  WriteColumns(Out("case2_spread.csv"), "run", index, spread);
  std::vector<std::string> names = {"reference"};
  for (const Controller& c : kControllers) names.push_back(c.title);
  const std::string fig8 = Figure("case2_tracking", Out("case2_tracking.csv"), AxisPanels(names, "deg"),
                                  "Case 2, run 0: tracking (paper Fig. 8)", "deg");
  names.erase(names.begin());
  const std::string fig9 = Figure("case2_torques", Out("case2_torques.csv"), AxisPanels(names, "N m"),
                                  "Case 2, run 0: control torques (paper Fig. 9)");
  const std::string fig_spread =
      Figure("case2_spread", Out("case2_spread.csv"), AxisPanels(names, "deg"),
             "Case 2: RMS tracking error of every Monte Carlo run", "", "Monte Carlo run");

  page_ << "## Case 2: sine references, uncertain inertia\n\n"
        << "Sines of 30, 30 and 45 deg at 0.2, 0.25 and 0.1 Hz, no wind; the plant's inertia is "
           "I (1 + U[0, 0.25]) per axis, drawn by a Monte Carlo sweep of "
        << num_runs
        << " runs (`diagrams/paper/case2_*.sweep.yaml`, seed 7, the same draws for every controller), while "
           "the laws keep the nominal b. RMS over the whole 10 s; control effort is the RMS of the law's "
           "torque. Run 0 (inertia scale "
        << inertia_of_run0 << ") is plotted.\n\n"
        << table.str() << "\n";
  {
    // What the torques show: the sign switching of the SMC-LESO law.
    const YAML::Node tuned = YAML::LoadFile(Tuned(kControllers[0]));
    const double eta = tuned["blocks"]["ctrl"]["eta"][0].as<double>();
    double ratio = 0.0;
    for (int a = 0; a < 3; ++a) ratio += effort["smc_leso"][a].mean / effort["smc_neso"][a].mean / 3.0;
    page_ << "SMC-LESO's RMS torque is on average " << Fixed(ratio, 1)
          << " times SMC-NESO's: its law switches with sign(s) (the paper's choice) and a tuned eta of "
          << Fixed(eta, 3)
          << " N m, so the torque chatters by about +-eta at the 50 Hz rate (Fig. 9), and so does the "
             "attitude, a little. The `smc` block's `switching: sat` (a boundary layer) removes that "
             "chatter; the reproduction keeps the paper's sign. LADRC's mean RMS error, "
          << Fixed(err["ladrc"][0].mean / kDeg, 2) << "/" << Fixed(err["ladrc"][1].mean / kDeg, 2) << "/"
          << Fixed(err["ladrc"][2].mean / kDeg, 2)
          << " deg, is a lag: its law u0 = omega_c^2 (r - z1) - 2 omega_c z2 (docs/paper_blocks.md#ladrc) has no "
             "feedforward of rdot and rddot, which a sine needs.\n\n";
  }
  page_ << fig8 << "\n" << fig9 << "\n" << fig_spread << "\n";

  bool mean_best = true, worst_best = true;
  std::string numbers;
  for (const Controller& c : kControllers) {
    numbers += (numbers.empty() ? "" : "; ") + c.title + " mean ";
    for (int a = 0; a < 3; ++a) numbers += (a ? "/" : "") + Fixed(err[c.id][a].mean / kDeg, 4);
    numbers += ", worst ";
    for (int a = 0; a < 3; ++a) numbers += (a ? "/" : "") + Fixed(err[c.id][a].worst / kDeg, 4);
    if (c.id == "smc_leso") continue;
    for (int a = 0; a < 3; ++a) {
      mean_best = mean_best && err["smc_leso"][a].mean < err[c.id][a].mean;
      worst_best = worst_best && err["smc_leso"][a].worst < err[c.id][a].worst;
    }
  }
  Claim("Case 2: under inertia uncertainty SMC-LESO has the least mean RMS tracking error on every axis", mean_best,
        numbers + " deg (roll/pitch/yaw)");
  Claim("Case 2: and the least worst-case RMS tracking error on every axis", worst_best, "as above");
}

void Reproduction::Case3() {
  // Steady windows: the last 2 s of each reference level (levels change at 1, 5 and 9 s).
  const std::vector<std::pair<double, double>> windows = {{3, 5}, {7, 9}, {11, 12}};
  Table table({"dM (rad/s^2)", "controller", "roll RMS error (deg)", "pitch", "yaw", "mean of axes",
               "estimate RMS error 1-12 s (rad/s^2), roll/pitch/yaw"});
  std::map<std::string, double> mean_err;  // "<dM> <id>"
  std::string figures;
  std::map<std::string, std::string> numbers;
  for (const std::string dm : {"0.3", "3"}) {
    std::map<std::string, CsvTable> runs;
    for (const Controller& c : {kControllers[0], kControllers[1]}) {
      const CsvTable t = Run("case3_" + c.id + ".yaml", c, {"dM=" + dm}, "case3_" + c.id + "_dM" + dm + ".csv");
      std::array<double, 3> e{};
      std::string est;
      for (int a = 0; a < 3; ++a) {
        e[a] = RmsOver(t.data[0], TrackingError(t, a), windows) / kDeg;
        est += (a ? "/" : "") + Num(WindowStats(t.data[0], EstimateError(t, a), 1, 12).rms);
      }
      const double mean = (e[0] + e[1] + e[2]) / 3.0;
      mean_err[dm + " " + c.id] = mean;
      numbers[dm] += (numbers[dm].empty() ? "" : ", ") + c.title + " " + Fixed(mean, 4);
      table.Row({dm, c.title, Fixed(e[0], 4), Fixed(e[1], 4), Fixed(e[2], 4), Fixed(mean, 4), est});
      runs[c.id] = t;
    }
    std::vector<std::pair<std::string, std::vector<double>>> att;
    for (int a = 0; a < 3; ++a) {
      const std::string i = "[" + std::to_string(a) + "]";
      att.push_back({std::string(kAxes[a]) + " reference", Col(runs["smc_leso"], "ref.y" + i)});
      for (const Controller& c : {kControllers[0], kControllers[1]})
        att.push_back({std::string(kAxes[a]) + " " + c.title, TrackingError(runs[c.id], a)});
    }
    const std::string name = "case3_dM" + std::string(dm == "3" ? "3" : "0_3");
    WriteColumns(Out(name + ".csv"), "t", runs["smc_leso"].data[0], att);
    figures += Figure(name, Out(name + ".csv"), AxisPanels({"SMC-LESO", "SMC-NESO"}, "deg"),
                      "Case 3, dM = " + dm + ": tracking errors (paper Fig. " + (dm == "3" ? "11" : "10") + ")",
                      "deg") +
               "\n";
  }
  page_ << "## Case 3: piecewise references, uniform random disturbance\n\n"
        << "Piecewise references (levels at 0, 1, 5 and 9 s), and on each axis a uniform random disturbance "
           "in [-dM, dM] rad/s^2 held at 50 Hz (`uniform_noise`, seed 1), dM = 0.3 and 3 "
           "(`diagrams/paper/case3_*.yaml`, 12 s). The tracking error is the RMS over the last 2 s of each "
           "level ([3, 5), [7, 9), [11, 12] s), where the disturbance, not the reference, moves it.\n\n"
        << table.str() << "\n" << figures;
  Claim("Case 3: with the large disturbance (dM = 3) the LESO rejects it better (SMC-LESO's steady error below "
        "SMC-NESO's)",
        mean_err["3 smc_leso"] < mean_err["3 smc_neso"], "mean RMS error, deg: " + numbers["3"]);
  Claim("Case 3: with the small disturbance (dM = 0.3) the NESO rejects it better",
        mean_err["0.3 smc_neso"] < mean_err["0.3 smc_leso"], "mean RMS error, deg: " + numbers["0.3"]);
}

void Reproduction::Experiment1() {
  Table table({"controller", "AME (deg)", "STD (deg)", "RMS (deg)", "RMS^2 - AME^2 - STD^2 (deg^2)"});
  std::map<std::string, ErrorStats> st;
  std::vector<std::pair<std::string, std::vector<double>>> roll;
  std::vector<double> time;
  for (const Controller& c : kControllers) {
    const CsvTable t = Run("exp1_" + c.id + ".yaml", c, {}, "exp1_" + c.id + ".csv");
    time = t.data[0];
    const std::vector<double> e = TrackingError(t, 0);
    ErrorStats s = WindowStats(t.data[0], e, 10, 20);
    st[c.id] = s;
    const double a = s.ame / kDeg, d = s.std / kDeg, r = s.rms / kDeg;
    table.Row({c.title, Fixed(a, 4), Fixed(d, 4), Fixed(r, 4), Num(r * r - a * a - d * d, 2)});
    if (roll.empty()) roll.push_back({"roll reference", Col(t, "ref.y[0]")});
    roll.push_back({"roll " + c.title, Col(t, "plant.angles[0]")});
    roll.push_back({"error " + c.title, e});
  }
  WriteColumns(Out("exp1_roll.csv"), "t", time, roll);
  std::vector<PlotPanel> panels = {{{"roll reference"}, "roll (deg)", {}}, {{}, "roll error (deg)", {}}};
  for (const Controller& c : kControllers) {
    panels[0].signals.push_back("roll " + c.title);
    panels[1].signals.push_back("error " + c.title);
  }
  const std::string fig = Figure("exp1_roll", Out("exp1_roll.csv"), panels,
                                 "Experiment analogue 1: a 60 deg roll step with the gust", "deg");
  page_ << "## Experiment analogue 1 (the paper's Table 2)\n\n"
        << "A 60 deg roll step at t = 0 with the wind gust, pitch and yaw held at 0, over 20 s "
           "(`diagrams/paper/exp1_*.yaml`). Steady state is [10, 20] s. Our statistics obey "
           "RMS^2 = AME^2 + STD^2 (last column, rounding only); the paper's Table 2 does not, so only its "
           "orderings are compared.\n\n"
        << table.str() << "\n" << fig << "\n";
  auto order = [&](auto get) {
    std::vector<const Controller*> v;
    for (const Controller& c : kControllers) v.push_back(&c);
    std::sort(v.begin(), v.end(), [&](auto* x, auto* y) { return get(st[x->id]) < get(st[y->id]); });
    std::string s;
    for (auto* c : v) s += (s.empty() ? "" : " < ") + c->title + " " + Fixed(get(st[c->id]) / kDeg, 4);
    return std::make_pair(v.front()->id == "smc_leso", s);
  };
  const auto ame = order([](const ErrorStats& s) { return s.ame; });
  const auto sd = order([](const ErrorStats& s) { return s.std; });
  const auto rms = order([](const ErrorStats& s) { return s.rms; });
  Claim("Table 2: SMC-LESO has the least steady-state AME of the roll error", ame.first, ame.second + " deg");
  Claim("Table 2: SMC-LESO has the least STD", sd.first, sd.second + " deg");
  Claim("Table 2: SMC-LESO has the least RMS", rms.first, rms.second + " deg");
}

void Reproduction::Experiment2() {
  struct Stage {
    int axis;
    double gust, end;
  };
  const Stage stages[3] = {{0, 46, 55}, {2, 82, 88}, {1, 307, 340}};
  Table table({"controller", "roll: peak error after the 46 s gust (deg)", "yaw: after the 82 s gust",
               "pitch: after the 307 s gust", "RMS error of all axes over 340 s (deg)"});
  std::map<std::string, std::array<double, 3>> peak;
  std::vector<std::pair<std::string, std::vector<double>>> att;
  std::vector<double> time;
  for (const Controller& c : kControllers) {
    const CsvTable t = Run("exp2_" + c.id + ".yaml", c, {}, "exp2_" + c.id + ".csv");
    time = t.data[0];
    double sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      const ErrorStats s = WindowStats(time, TrackingError(t, a), 0, 340);
      sum += s.rms * s.rms;
    }
    std::vector<std::string> row = {c.title};
    for (int k = 0; k < 3; ++k) {
      peak[c.id][k] = MaxAbsOver(time, TrackingError(t, stages[k].axis), stages[k].gust, stages[k].end) / kDeg;
      row.push_back(Fixed(peak[c.id][k], 3));
    }
    row.push_back(Fixed(std::sqrt(sum / 3.0) / kDeg, 3));
    table.Row(row);
    for (int a = 0; a < 3; ++a) {
      const std::string i = "[" + std::to_string(a) + "]";
      if (c.id == "smc_leso") att.push_back({std::string(kAxes[a]) + " reference", Col(t, "ref.y" + i)});
      att.push_back({std::string(kAxes[a]) + " " + c.title, Col(t, "plant.angles" + i)});
    }
  }
  WriteColumns(Out("exp2_attitudes.csv"), "t", time, att);
  std::vector<std::string> names = {"reference"};
  for (const Controller& c : kControllers) names.push_back(c.title);
  const std::string fig = Figure("exp2_attitudes", Out("exp2_attitudes.csv"), AxisPanels(names, "deg"),
                                 "Experiment analogue 2: the three-stage flight, 340 s", "deg");
  page_ << "## Experiment analogue 2: the three-stage flight\n\n"
        << "340 s (`diagrams/paper/exp2_*.yaml`): roll works in [35, 55] s, yaw in [80, 88] s and pitch in "
           "[300, 340] s (a 20 deg command on that axis); step gusts of 1 rad/s^2 arrive on roll at 46 s, "
           "on yaw at 82 s and on pitch at 307 s, over the wind gust of eq. 2. The peak error is the "
           "largest |error| of the gusted axis from the gust to the end of its stage.\n\n"
        << table.str() << "\n" << fig << "\n";
  bool least = true;
  std::string numbers;
  for (const Controller& c : kControllers) {
    numbers += (numbers.empty() ? "" : "; ") + c.title + " ";
    for (int k = 0; k < 3; ++k) numbers += (k ? "/" : "") + Fixed(peak[c.id][k], 3);
    if (c.id != "smc_leso")
      for (int k = 0; k < 3; ++k) least = least && peak["smc_leso"][k] < peak[c.id][k];
  }
  Claim("Flight test: SMC-LESO holds the attitude through the step gusts with the least deviation", least,
        "peak error after each gust, deg: " + numbers + " (roll/yaw/pitch)");
}

void Reproduction::WritePage() {
  std::ofstream out(o_.results);
  out << "# Reproducing the paper: SMC-LESO against SMC-NESO and LADRC\n\n"
      << "This page is written by `make paper` (`examples/paper/reproduce.cc`); every number and verdict on it "
         "comes from the runs it made. Do not edit it by hand: run `make paper TUNE=0` (the shipped tuned "
         "gains of `diagrams/tuned/`) or `make paper` (tune afresh first).\n\n"
      << "- gains: " << (o_.tune ? "tuned in this run by the ABC search (`diagrams/tuning/*.tune.yaml`)"
                                 : "the shipped tuned gains, `diagrams/tuned/*.params.yaml`")
      << "\n- runs: " << runs_ << " simulations (`make paper` prints its wall time)\n\n"
      << "## The paper's claims\n\n"
      << "The paper's text is not in this repository. Its claims, as this project's issues "
         "relay them, are that SMC-LESO outperforms SMC-NESO and LADRC in tracking, in estimating the "
         "lumped disturbance, under inertia uncertainty and in the experiments (Table 2, the flight "
         "test); that the LESO rejects a large disturbance better and the NESO a small one; and that the "
         "ABC search converges. Each is split below into statements our runs can check. \"Holds\" means "
         "our numbers show it; the numbers are next to it.\n\n"
      << "| claim | in our runs | numbers |\n|:---|:---|:---|\n"
      << claims_.str() << "\n"
      << page_.str();
  if (!out) throw std::runtime_error("cannot write " + o_.results);
}

int Reproduction::Main() {
  const auto start = std::chrono::steady_clock::now();
  if (o_.tune) Tune();
  Case1();
  Case2();
  Case3();
  Experiment1();
  Experiment2();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WritePage();
  // The wall time goes to the console, not into the committed page, so
  // that a rerun that changes nothing leaves the tree clean.
  std::cout << "wrote " << o_.results << " (" << runs_ << " runs, " << Fixed(seconds, 1) << " s on "
            << std::thread::hardware_concurrency() << " cores, " << o_.threads << " threads"
            << (o_.tune ? ", tuning " + Fixed(tune_seconds_, 1) + " s" : std::string()) << "); CSVs and figures in "
            << o_.out << "\n";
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
  app.add_flag("--tune", o.tune, "tune the three controllers first (else use diagrams/tuned)");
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
