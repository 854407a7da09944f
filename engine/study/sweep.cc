#include "blockflow/engine/study/sweep.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <climits>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>

#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/integers.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/load/values.h"
#include "blockflow/engine/logs/log_formats.h"
#include "blockflow/engine/random.h"
#include "blockflow/engine/signal_ref.h"
#include "blockflow/engine/study/diagram_parameters.h"
#include "blockflow/engine/study/study_file.h"

namespace blockflow {

namespace fs = std::filesystem;
using namespace loader_internal;

// ---------------------------------------------------------------------------
// Sweeps.

namespace {
SweepSpec LoadSweepSpecFrom(const std::string& path, const YAML::Node& root, DiagnosticList& errors);
}  // namespace

SweepSpec LoadSweepSpec(const std::string& path) {
  DiagnosticList errors;
  const YAML::Node root = ReadStudyFile(path, errors);
  return LoadSweepSpecFrom(path, root, errors);
}

SweepSpec LoadSweepSpecFromString(const std::string& yaml, const std::string& file) {
  DiagnosticList errors;
  const YAML::Node root = ReadStudyText(yaml, file, errors);
  return LoadSweepSpecFrom(file, root, errors);
}

namespace {
SweepSpec LoadSweepSpecFrom(const std::string& path, const YAML::Node& root, DiagnosticList& errors) {
  SweepSpec spec;
  const Origin origin{path};
  bool have_grid = false, have_mc = false;
  spec.base = ParseStudy(path, root, "a sweep file",
                         {"grid", "monte_carlo", "noise", "metrics", "save_runs", "seed"}, errors,
                         [&](const RawEntry& e) {
    if (e.key == "grid") {
      have_grid = true;
      if (!e.value.IsMap()) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), "grid: is a map of block.param: values");
        return;
      }
      for (const RawEntry& a : MapEntries(e.value, origin, "grid", errors)) {
        SweepAxis axis;
        axis.name = a.key;
        axis.loc = a.loc();
        if (a.value.IsSequence()) {
          for (const YAML::Node& v : a.value) axis.values.push_back(NumberOf(v, origin, a.key, errors));
        } else if (a.value.IsMap() && a.value["from"] && a.value["to"] && a.value["count"]) {
          const double from = NumberOf(a.value["from"], origin, a.key + " from", errors);
          const double to = NumberOf(a.value["to"], origin, a.key + " to", errors);
          const std::optional<long long> count =
              IntegerOf(a.value["count"], origin, a.key + " count", 1, kMaxAxisValues, errors);
          if (!count) continue;
          for (long long i = 0; i < *count; ++i)
            axis.values.push_back(*count == 1 ? from
                                              : from + (to - from) * static_cast<double>(i) /
                                                           static_cast<double>(*count - 1));
        } else {
          errors.Add(ErrorKind::kBadValue, a.value_loc(),
                     a.key + ": expected a list of values or {from, to, count}");
          continue;
        }
        if (axis.values.empty()) errors.Add(ErrorKind::kBadValue, a.value_loc(), a.key + ": no values");
        spec.grid.push_back(axis);
      }
    } else if (e.key == "monte_carlo") {
      have_mc = true;
      if (!e.value.IsMap()) {
        errors.Add(ErrorKind::kBadValue, e.value_loc(), "monte_carlo: is a map {runs, seed, parameters}");
        return;
      }
      for (const RawEntry& k : MapEntries(e.value, origin, "monte_carlo", errors)) {
        if (k.key == "runs") {
          if (std::optional<long long> runs = IntegerOf(k.value, origin, "runs", 1, kMaxSweepRuns, errors))
            spec.runs = static_cast<size_t>(*runs);
        } else if (k.key == "seed") {
          if (std::optional<long long> seed = IntegerOf(k.value, origin, "seed", 0, kMaxSeed, errors))
            spec.seed = static_cast<std::uint32_t>(*seed);
        } else if (k.key == "parameters") {
          if (!k.value.IsMap()) {
            errors.Add(ErrorKind::kBadValue, k.value_loc(), "parameters: is a map of block.param: distribution");
            continue;
          }
          for (const RawEntry& p : MapEntries(k.value, origin, "parameters", errors)) {
            SweepDraw d;
            d.name = p.key;
            d.loc = p.loc();
            YAML::Node dist = p.value;
            bool scale = false;
            if (dist.IsMap() && dist.size() == 1 && dist["scale"]) {
              scale = true;
              dist = dist["scale"];
            }
            if (dist.IsMap() && dist.size() == 1 && dist["uniform"]) {
              d.kind = scale ? SweepDraw::Kind::kScaleUniform : SweepDraw::Kind::kUniform;
              if (!PairOf(dist["uniform"], origin, p.key + " uniform", &d.a, &d.b, errors)) continue;
              if (!(d.a <= d.b)) {
                errors.Add(ErrorKind::kOutOfRange, LocOf(dist["uniform"], origin),
                           p.key + " uniform: [a, b] needs a <= b, got [" + Number(d.a) + ", " + Number(d.b) + "]");
                continue;
              }
            } else if (dist.IsMap() && dist.size() == 1 && dist["normal"]) {
              d.kind = scale ? SweepDraw::Kind::kScaleNormal : SweepDraw::Kind::kNormal;
              if (!PairOf(dist["normal"], origin, p.key + " normal", &d.a, &d.b, errors)) continue;
              if (!(d.b >= 0)) {
                errors.Add(ErrorKind::kOutOfRange, LocOf(dist["normal"], origin),
                           p.key + " normal: [mean, std] needs std >= 0, got " + Number(d.b));
                continue;
              }
            } else {
              errors.Add(ErrorKind::kBadValue, p.value_loc(),
                         p.key + ": expected {uniform: [a, b]}, {normal: [mean, std]} or "
                                 "{scale: {uniform: [a, b]}} (nominal * (1 + draw))");
              continue;
            }
            spec.draws.push_back(d);
          }
        } else {
          errors.Add(ErrorKind::kUnknownKey, k.loc(),
                     "unknown key '" + k.key + "' in monte_carlo; it has runs, seed, parameters");
        }
      }
    } else if (e.key == "noise") {
      spec.noise_loc = e.loc();
      const std::string v = e.value.IsScalar() ? e.value.Scalar() : "";
      if (v == "per_run") spec.noise_per_run = true;
      else if (v == "fixed") spec.noise_per_run = false;
      else errors.Add(ErrorKind::kBadValue, e.value_loc(), "noise: is per_run or fixed");
    } else if (e.key == "metrics") {
      spec.metrics = ParseMeasures(e, true, errors);
    } else if (e.key == "save_runs") {
      const std::string v = e.value.IsScalar() ? e.value.Scalar() : "";
      if (v == "true" || v == "false") spec.save_runs = v == "true";
      else errors.Add(ErrorKind::kBadValue, e.value_loc(), "save_runs: is true or false");
    } else if (e.key == "seed") {
      if (std::optional<long long> seed = IntegerOf(e.value, origin, "seed", 0, kMaxSeed, errors))
        spec.seed = static_cast<std::uint32_t>(*seed);
    }
  });
  const SourceLoc top = LocOf(root, origin);
  if (!spec.noise_loc.known()) spec.noise_loc = top;
  if (have_grid == have_mc)
    errors.Add(ErrorKind::kMissingKey, top, "a sweep has either grid: or monte_carlo:");
  if (have_mc && spec.runs == 0) errors.Add(ErrorKind::kMissingKey, top, "monte_carlo needs runs:");
  if (have_grid) {
    // The product of the axes, refused before it overflows.
    spec.runs = 1;
    std::string sizes;
    bool too_many = false;
    for (const SweepAxis& a : spec.grid) {
      sizes += (sizes.empty() ? "" : " x ") + std::to_string(a.values.size());
      too_many = too_many || a.values.size() > kMaxSweepRuns / std::max<size_t>(spec.runs, 1);
      if (!too_many) spec.runs *= a.values.size();
    }
    if (too_many)
      errors.Add(ErrorKind::kOutOfRange, top,
                 "the grid has " + sizes + " runs, more than the " + std::to_string(kMaxSweepRuns) +
                     " a sweep may hold");
  }
  if (spec.metrics.empty()) errors.Add(ErrorKind::kMissingKey, top, "missing 'metrics:'");
  errors.ThrowIfAny();
  return spec;
}
}  // namespace

std::pair<size_t, size_t> ParseRunRange(const std::string& text, size_t runs) {
  const SourceLoc where{"--runs"};
  const std::string expected = "expected A:B, run indices with 0 <= A < B <= " + std::to_string(runs) +
                               " (A: from A to the end), got '" + text + "'";
  const size_t colon = text.find(':');
  if (colon == std::string::npos) throw InputError(ErrorKind::kBadValue, where, expected);
  const long long limit = static_cast<long long>(runs);
  const std::optional<long long> begin = ParseInteger(std::string_view(text).substr(0, colon), 0, limit);
  const std::string_view rest = std::string_view(text).substr(colon + 1);
  const std::optional<long long> end = rest.empty() ? std::optional<long long>(limit) : ParseInteger(rest, 0, limit);
  if (!begin || !end) {
    // Digits that only fall out of range are a range problem, not a typo.
    const bool digits = ParseInteger(std::string_view(text).substr(0, colon), 0, LLONG_MAX) &&
                        (rest.empty() || ParseInteger(rest, 0, LLONG_MAX));
    if (digits)
      throw InputError(ErrorKind::kOutOfRange, where,
                       "the sweep has runs 0 to " + std::to_string(runs - 1) + ", got '" + text + "'");
    throw InputError(ErrorKind::kBadValue, where, expected);
  }
  if (*begin >= *end)
    throw InputError(ErrorKind::kOutOfRange, where, "the range '" + text + "' is empty; " + expected);
  return {static_cast<size_t>(*begin), static_cast<size_t>(*end)};
}

size_t SweepOutcome::failed() const {
  size_t n = 0;
  for (const SweepRun& r : runs) n += !r.outcome.ok;
  return n;
}

namespace {

// The sweep's parameters in the loaded diagram, each cited by its entry.
ParameterRef SweptParameter(const Diagram& d, const std::string& name, const SourceLoc& loc,
                            DiagnosticList& errors) {
  try {
    return FindParameterRef(d, name);
  } catch (const std::invalid_argument& e) {
    errors.Add(ErrorKind::kUnknownParameter, loc, "cannot sweep '" + name + "': " + e.what());
    return ParameterRef{};
  }
}

// Every value a run of the sweep gets, checked against the parameters'
// rules before the first run: the grid's values, each run's draws (the
// first refusal of each column, with how many runs it hits) and each run's
// noise seeds.
class SweepValueCheck {
 public:
  explicit SweepValueCheck(DiagnosticList& errors) : errors_(errors) {}

  void Grid(const Diagram& d, const SweepAxis& axis, const ParameterRef& ref) {
    for (double v : axis.values)
      if (std::string problem = RuleOf(d, ref).Check(v); !problem.empty()) {
        errors_.Add(ErrorKind::kOutOfRange, axis.loc, "grid " + axis.name + ": " + problem);
        return;
      }
  }

  // One column of values (a draw, or a block's noise seed) over the runs.
  void Column(const ValueRule& rule, const std::string& column, const std::string& what,
              const SourceLoc& loc, const std::vector<SweepRun>& runs, const std::function<double(const SweepRun&)>& value) {
    size_t refused = 0;
    const SweepRun* first = nullptr;
    std::string problem;
    for (const SweepRun& r : runs) {
      std::string p = rule.Check(value(r));
      if (p.empty()) continue;
      if (refused++ == 0) {
        first = &r;
        problem = p;
      }
    }
    if (refused == 0) return;
    errors_.Add(ErrorKind::kOutOfRange, loc,
                "run " + std::to_string(first->index) + ": " + what + " " + column + " " + problem +
                    (refused > 1 ? " (and " + std::to_string(refused - 1) + " more of the " +
                                       std::to_string(runs.size()) + " runs)"
                                 : ""));
  }

 private:
  DiagnosticList& errors_;
};

}  // namespace

namespace {

// The block parameters that the runs' diagram parameters reach, derived
// once per distinct set of values (in index order, before any run), and
// checked against their rules; every refusal is reported (the first run
// of each problem, and how many runs it hits), citing the diagram
// parameter's entry.
class DerivedRuns {
 public:
  // `columns`: each diagram parameter's column in SweepRun::values.
  void Derive(const DiagramParameters& dparams, const std::vector<size_t>& columns, const SourceLoc& loc,
              const SweepOutcome& outcome) {
    begin_ = outcome.runs.empty() ? 0 : outcome.runs.front().index;
    struct Refusal {
      const SweepRun* first;
      size_t runs;
    };
    std::map<std::vector<double>, size_t> known;  // values -> derivation
    std::vector<std::string> problem_of;           // by derivation; "" when admitted
    std::vector<std::pair<std::string, Refusal>> refused;
    std::vector<double> values(dparams.size());
    for (const SweepRun& r : outcome.runs) {
      for (size_t k = 0; k < columns.size(); ++k) values[k] = r.values[columns[k]];
      auto [it, fresh] = known.emplace(values, derived_.size());
      if (fresh) {
        std::string problem;
        try {
          derived_.push_back(dparams.Derive(values));
        } catch (const InputError& e) {
          problem = std::string(": ") + (e.diagnostics().empty() ? e.what() : e.diagnostics().front().message);
        } catch (const std::invalid_argument& e) {
          problem = std::string(" ") + e.what();
        }
        if (!problem.empty()) derived_.emplace_back();
        problem_of.push_back(problem);
      }
      run_derivation_.push_back(it->second);
      const std::string& problem = problem_of[it->second];
      if (problem.empty()) continue;
      auto same = std::find_if(refused.begin(), refused.end(), [&](const auto& x) { return x.first == problem; });
      if (same == refused.end()) refused.push_back({problem, {&r, 1}});
      else ++same->second.runs;
    }
    DiagnosticList errors;
    for (const auto& [problem, refusal] : refused) {
      std::string with;
      for (size_t k = 0; k < dparams.size(); ++k)
        with += (k ? ", " : "") + dparams.name(k) + " = " + Number(refusal.first->values[columns[k]]);
      errors.Add(ErrorKind::kOutOfRange, loc,
                 "run " + std::to_string(refusal.first->index) + ": " + with + problem +
                     (refusal.runs > 1 ? " (and " + std::to_string(refusal.runs - 1) + " more of the " +
                                             std::to_string(outcome.runs.size()) + " runs)"
                                       : ""));
    }
    errors.ThrowIfAny();
  }

  // The derived values of run `index`.
  const std::vector<std::vector<double>>& Of(size_t index) const { return derived_[run_derivation_[index - begin_]]; }

 private:
  std::vector<std::vector<std::vector<double>>> derived_;  // by distinct set of values
  std::vector<size_t> run_derivation_;                     // by run, from begin_
  size_t begin_ = 0;
};

// What a sweep needs of its diagram, worked out once before the runs: the
// parameters it sets, one column per value a run gets, the noise sources
// it reseeds, the measures and the log.
class SweepPlan {
 public:
  SweepPlan(const SweepSpec& spec, const BlockRegistry& registry, const std::string& runs_dir)
      : spec_(spec), loaded_(LoadDiagram(spec.base.diagram, registry, spec.base.load)), d_(*loaded_.diagram) {
    FindParameters(registry);
    measures_ = std::make_unique<MeasureSet>(d_, spec.metrics);
    log_ = measures_->log();
    // Saved runs keep what the diagram logs as well.
    if (!runs_dir.empty())
      for (const PortRef& p : loaded_.log_signals)
        if (std::find(log_.begin(), log_.end(), p) == log_.end()) log_.push_back(p);
    for (int b = 0; b < d_.num_blocks(); ++b)
      if (d_.block(b).FindParameter("seed") >= 0) seeded_.push_back(b);
  }

  // The summary's columns: the grid's axes, then one per drawn entry (a
  // whole parameter drawn at random gets one draw per entry), and the
  // metrics.
  void NameColumns(SweepOutcome& outcome) const {
    for (const SweepAxis& a : spec_.grid) outcome.parameter_columns.push_back(a.name);
    for (const Column& col : draw_columns_) {
      const std::string& name = spec_.draws[col.draw].name;
      if (draw_dparam_[col.draw] >= 0) {
        outcome.parameter_columns.push_back(name);
        continue;
      }
      const size_t entries = d_.block(draws_[col.draw].block).parameter(draws_[col.draw].param).value.size();
      outcome.parameter_columns.push_back(draws_[col.draw].index >= 0 || entries == 1
                                              ? name
                                              : name + "[" + std::to_string(col.index) + "]");
    }
    for (const Measure& m : spec_.metrics) outcome.metric_names.push_back(m.name);
  }

  // A run's values depend on its index (and seed) only.
  std::vector<double> ValuesOf(size_t index, std::uint32_t run_seed) const {
    std::vector<double> v(spec_.grid.size());
    size_t rest = index;
    for (size_t a = spec_.grid.size(); a-- > 0;) {
      v[a] = spec_.grid[a].values[rest % spec_.grid[a].values.size()];
      rest /= spec_.grid[a].values.size();
    }
    PortableRandom random(run_seed);
    for (const Column& col : draw_columns_) v.push_back(Draw(col, random));
    return v;
  }

  // Every value the runs will get, checked before the first of them.
  void CheckValues(const SweepOutcome& outcome) const {
    DiagnosticList errors;
    SweepValueCheck check(errors);
    for (size_t k = 0; k < axes_.size(); ++k)
      if (axis_dparam_[k] < 0) check.Grid(d_, spec_.grid[k], axes_[k]);
    for (size_t c = 0; c < draw_columns_.size(); ++c) {
      const size_t column = spec_.grid.size() + c;
      if (draw_dparam_[draw_columns_[c].draw] >= 0) continue;  // checked by DeriveDiagramParameters
      check.Column(RuleOf(d_, draws_[draw_columns_[c].draw]), outcome.parameter_columns[column], "the draw of",
                   spec_.draws[draw_columns_[c].draw].loc, outcome.runs,
                   [&](const SweepRun& r) { return r.values[column]; });
    }
    if (spec_.noise_per_run)
      for (int b : seeded_) {
        const ParameterDecl& seed = d_.block(b).parameter(d_.block(b).FindParameter("seed"));
        check.Column(seed.rule, d_.block(b).name() + ".seed", "the noise seed", spec_.noise_loc, outcome.runs,
                     [&](const SweepRun& r) { return static_cast<double>(SeedForRun(r.seed, b)); });
      }
    errors.ThrowIfAny();
  }

  void DeriveDiagramParameters(const SweepOutcome& outcome) {
    if (!dparams_->empty()) derived_.Derive(*dparams_, dparam_column_, dparam_loc_.front(), outcome);
  }

  // Gives a run's context its values and its noise seeds: the derived
  // values first, so that a block parameter the sweep sets itself wins.
  void SetUp(const SweepRun& run, Context& c) const {
    if (!dparams_->empty()) dparams_->Apply(derived_.Of(run.index), c);
    size_t k = 0;
    for (; k < axes_.size(); ++k)
      if (axis_dparam_[k] < 0) SetParameter(c, axes_[k], run.values[k]);
    for (const Column& col : draw_columns_) {
      if (draw_dparam_[col.draw] >= 0) {
        ++k;
        continue;
      }
      ParameterRef r = draws_[col.draw];
      r.index = col.index;
      SetParameter(c, r, run.values[k++]);
    }
    if (spec_.noise_per_run)
      for (int b : seeded_) c.SetParameterElement(b, d_.block(b).FindParameter("seed"), 0, SeedForRun(run.seed, b));
  }

  const Diagram& diagram() const { return d_; }
  // What each saved run's log says of the diagram (engine/logs/log_formats.h).
  LogMetadata LogMetadataOfRuns() const {
    LogMetadata meta;
    meta.diagram_file = loaded_.file;
    meta.diagram_name = loaded_.name;
    meta.diagram_yaml = ReadRegularFile(loaded_.file, size_t{16} << 20).text;
    meta.column_labels = loaded_.column_labels;
    return meta;
  }
  const SimulationOptions& options() const { return loaded_.options; }
  const MeasureSet& measures() const { return *measures_; }
  const std::vector<PortRef>& log() const { return log_; }

 private:
  struct Column {
    size_t draw;  // into spec.draws
    int index;    // the entry drawn
  };

  // A name without a dot is a diagram parameter (DiagramParameters),
  // one with a dot a block's.
  void FindParameters(const BlockRegistry& registry);

  double Draw(const Column& col, PortableRandom& random) const {
    const SweepDraw& dr = spec_.draws[col.draw];
    const ParameterRef& r = draws_[col.draw];
    const double nominal = draw_dparam_[col.draw] >= 0 ? dparams_->nominal(draw_dparam_[col.draw])
                                                       : d_.block(r.block).parameter(r.param).value.at(col.index);
    switch (dr.kind) {
      case SweepDraw::Kind::kUniform: return dr.a + (dr.b - dr.a) * random.Uniform();
      case SweepDraw::Kind::kNormal: return dr.a + dr.b * random.Normal();
      case SweepDraw::Kind::kScaleUniform: return nominal * (1 + dr.a + (dr.b - dr.a) * random.Uniform());
      case SweepDraw::Kind::kScaleNormal: return nominal * (1 + dr.a + dr.b * random.Normal());
    }
    return 0.0;
  }

  const SweepSpec& spec_;
  LoadedDiagram loaded_;
  const Diagram& d_;
  std::vector<ParameterRef> axes_, draws_;
  // Diagram parameters: their index in dparams_ by axis and by draw (-1: a
  // block's), their column in SweepRun::values and their entries.
  std::vector<int> axis_dparam_, draw_dparam_;
  std::vector<size_t> dparam_column_;
  std::vector<SourceLoc> dparam_loc_;
  std::unique_ptr<DiagramParameters> dparams_;
  DerivedRuns derived_;
  std::vector<Column> draw_columns_;
  std::vector<int> seeded_;  // blocks with a `seed` parameter: noise sources
  std::unique_ptr<MeasureSet> measures_;
  std::vector<PortRef> log_;
};

void SweepPlan::FindParameters(const BlockRegistry& registry) {
  DiagnosticList errors;
  std::vector<std::string> names;
  auto find = [&](const std::string& name, const SourceLoc& loc, std::vector<int>& dparam) {
    if (!DiagramParameters::Names(name)) {
      dparam.push_back(-1);
      return SweptParameter(d_, name, loc, errors);
    }
    dparam.push_back(static_cast<int>(names.size()));
    names.push_back(name);
    dparam_loc_.push_back(loc);
    return ParameterRef{name};
  };
  for (const SweepAxis& a : spec_.grid) {
    axes_.push_back(find(a.name, a.loc, axis_dparam_));
    if (axis_dparam_.back() >= 0) dparam_column_.push_back(axes_.size() - 1);
  }
  for (const SweepDraw& dr : spec_.draws) draws_.push_back(find(dr.name, dr.loc, draw_dparam_));
  dparams_ = std::make_unique<DiagramParameters>(spec_.base.diagram, registry, spec_.base.load, d_, names,
                                                 dparam_loc_, errors);
  errors.ThrowIfAny();
  for (size_t k = 0; k < draws_.size(); ++k)
    if (draw_dparam_[k] < 0 && RuleOf(d_, draws_[k]).integer)
      errors.Add(ErrorKind::kBadValue, spec_.draws[k].loc,
                 "cannot draw '" + spec_.draws[k].name + "' from a distribution: it is a whole number "
                 "(sweep it on a grid instead)");
  errors.ThrowIfAny();
  for (size_t k = 0; k < draws_.size(); ++k) {
    const ParameterRef& r = draws_[k];
    if (draw_dparam_[k] >= 0) {
      dparam_column_.push_back(spec_.grid.size() + draw_columns_.size());
      draw_columns_.push_back({k, 0});
      continue;
    }
    const size_t entries = d_.block(r.block).parameter(r.param).value.size();
    if (r.index >= 0) draw_columns_.push_back({k, r.index});
    else
      for (size_t i = 0; i < entries; ++i) draw_columns_.push_back({k, static_cast<int>(i)});
  }
}

void CheckRange(const SweepSpec& spec, size_t begin, size_t end) {
  if (begin > end) throw InputError(ErrorKind::kOutOfRange, SourceLoc{"--runs"}, "the range is empty");
  if (end - begin > kMaxRunsPerInvocation)
    throw InputError(ErrorKind::kOutOfRange, SourceLoc{spec.base.file},
                     "runs " + std::to_string(begin) + " to " + std::to_string(end - 1) + " are " +
                         std::to_string(end - begin) + " runs; one invocation runs at most " +
                         std::to_string(kMaxRunsPerInvocation) + " (split the sweep with --runs A:B)");
}

// Writes each run's log into `dir` (run_N.csv, .mat or .h5, in `format`);
// a file that cannot be written does not lose the run's metrics: the first
// failure is kept for the command.
class RunSaver {
 public:
  RunSaver(std::string dir, std::string format, LogMetadata meta, SweepOutcome& outcome)
      : dir_(std::move(dir)), format_(std::move(format)), meta_(std::move(meta)), outcome_(outcome) {
    if (dir_.empty()) return;
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec) throw WriteError(dir_, "cannot create the directory: " + ec.message());
  }
  void Save(size_t index, const MemorySink& sink) {
    if (dir_.empty()) return;
    const std::string extension = format_ == "csv" ? ".csv" : format_ == "h5" ? ".h5" : ".mat";
    const std::string path = (fs::path(dir_) / ("run_" + std::to_string(index) + extension)).string();
    try {
      WriteLogFile(sink, path, format_, meta_);
    } catch (const WriteError& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (outcome_.save_failures++ == 0) outcome_.save_failure = e.what();
    }
  }

 private:
  std::string dir_;
  std::string format_;
  LogMetadata meta_;
  SweepOutcome& outcome_;
  std::mutex mutex_;
};

// Runs [begin, end) as the plan gives them (index, seed, values), not yet
// run, and the summary's columns.
SweepOutcome PlannedRuns(const SweepSpec& spec, const SweepPlan& plan, size_t begin, size_t end) {
  SweepOutcome outcome;
  plan.NameColumns(outcome);
  outcome.planned = end - begin;
  outcome.runs.resize(end - begin);
  for (size_t i = 0; i < end - begin; ++i) {
    SweepRun& run = outcome.runs[i];
    run.index = begin + i;
    run.seed = SeedForRun(spec.seed, run.index);
    run.values = plan.ValuesOf(run.index, run.seed);
  }
  return outcome;
}

// Interrupted runs are neither results nor failures: only the finished
// ones are kept, and the outcome says which signal stopped the rest.
void KeepFinished(SweepOutcome& outcome) {
  const auto unfinished = std::remove_if(outcome.runs.begin(), outcome.runs.end(),
                                         [](const SweepRun& r) { return r.outcome.interrupted; });
  if (unfinished == outcome.runs.end()) return;
  outcome.runs.erase(unfinished, outcome.runs.end());
  outcome.interrupted = InterruptSignal() != 0 ? InterruptSignal() : SIGINT;
}

}  // namespace

struct SweepSession::Impl {
  Impl(const SweepSpec& spec, const BlockRegistry& registry, size_t begin, size_t end, const std::string& runs_dir,
       const std::string& runs_format)
      : spec(spec), plan(spec, registry, runs_dir), outcome(PlannedRuns(spec, plan, begin, end)), begin(begin) {
    plan.CheckValues(outcome);
    plan.DeriveDiagramParameters(outcome);
    saver = std::make_unique<RunSaver>(runs_dir, ResolveLogFormat("", runs_format), plan.LogMetadataOfRuns(),
                                       outcome);
    BatchRunner::Options o;
    o.simulation = plan.options();
    o.log = plan.log();
    options = std::move(o);
  }
  const SweepSpec& spec;
  SweepPlan plan;
  SweepOutcome outcome;
  size_t begin;
  std::unique_ptr<RunSaver> saver;
  BatchRunner::Options options;
  std::function<void(size_t, const MemorySink&)> log_handler;
  std::mutex log_mutex;
};

SweepSession::SweepSession(const SweepSpec& spec, const BlockRegistry& registry, size_t begin, size_t end,
                           const std::string& runs_dir, const std::string& runs_format) {
  end = std::min(end, spec.runs);
  CheckRange(spec, begin, end);
  impl_ = std::make_unique<Impl>(spec, registry, begin, end, runs_dir, runs_format);
}

SweepSession::~SweepSession() = default;

SweepOutcome& SweepSession::outcome() { return impl_->outcome; }

std::vector<RunOutcome> SweepSession::Run(size_t a, size_t b, int threads, const BatchRunner::Progress& progress) {
  Impl& s = *impl_;
  auto setup = [&](size_t index, Context& c) { s.plan.SetUp(s.outcome.runs[index - s.begin], c); };
  auto measure = [&](size_t index, const MemorySink& sink) {
    std::vector<double> values = s.plan.measures().Evaluate(sink);
    if (s.log_handler) {
      std::lock_guard<std::mutex> lock(s.log_mutex);
      s.log_handler(index, sink);
    } else {
      s.saver->Save(index, sink);
    }
    return values;
  };
  BatchRunner::Options o = s.options;
  o.threads = threads;
  BatchRunner runner(s.plan.diagram(), o);
  return runner.Run(a, b, setup, measure, progress);
}

void SweepSession::SetLogHandler(std::function<void(size_t, const MemorySink&)> handler) {
  impl_->log_handler = std::move(handler);
}

void SweepSession::SaveLog(size_t index, const MemorySink& log) { impl_->saver->Save(index, log); }

void SweepSession::Finish(double seconds) {
  KeepFinished(impl_->outcome);
  impl_->outcome.seconds = seconds;
}

SweepOutcome RunSweep(const SweepSpec& spec, const BlockRegistry& registry, int threads, size_t begin,
                      size_t end, bool progress, const std::string& runs_dir, const std::string& runs_format) {
  const auto start = std::chrono::steady_clock::now();
  end = std::min(end, spec.runs);
  SweepSession session(spec, registry, begin, end, runs_dir, runs_format);
  std::vector<RunOutcome> results =
      session.Run(begin, end, threads,
                  progress ? StderrProgress("sweep " + fs::path(spec.base.file).stem().string()) : nullptr);
  SweepOutcome& outcome = session.outcome();
  for (size_t i = 0; i < results.size(); ++i) outcome.runs[i].outcome = std::move(results[i]);
  session.Finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return std::move(outcome);
}

namespace {

// The CSV summary's first line, without its newline.
std::string SummaryHeader(const SweepOutcome& outcome) {
  std::string header = "run,seed";
  for (const std::string& c : outcome.parameter_columns) header += "," + c;
  for (const std::string& m : outcome.metric_names) header += "," + m;
  return header + ",status";
}

// A number as the CSV summary writes it.
std::string SummaryNumber(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

// Reads the rows of one shard's CSV summary into `outcome` (the runs
// planned for the merge, from outcome.runs[0].index), checking each against
// the plan; `from` holds, per run, where its row was ("" none yet).
// Returns the shard's "# stopped: ..." line, or "".
std::string ReadShard(const std::string& shard, const std::string& spec_file, SweepOutcome& outcome,
                      std::vector<std::string>& from) {
  const FileText file = ReadRegularFile(shard, kMaxShardBytes);
  if (!file.ok()) {
    throw InputError(file.problem == FileText::Problem::kTooLarge ? ErrorKind::kFileTooLarge : ErrorKind::kBadValue,
                     SourceLoc{shard}, file.message);
  }
  const std::string header = SummaryHeader(outcome);
  const size_t begin = outcome.runs.front().index, end = begin + outcome.runs.size();
  const size_t numbers = outcome.parameter_columns.size() + outcome.metric_names.size();
  const std::string_view text = file.text;
  std::string stopped;
  int line = 0;
  for (size_t pos = 0; pos < text.size();) {
    const size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string_view row = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line;
    const SourceLoc loc{shard, line, 1};
    auto fail = [&](const std::string& what) { throw InputError(ErrorKind::kBadValue, loc, what); };
    if (line == 1) {
      if (row != header)
        fail("this is not a summary of " + spec_file + ": its header is not '" + header + "'");
      continue;
    }
    if (row.starts_with("# stopped: ")) {
      stopped = std::string(row.substr(2));
      continue;
    }
    // run,seed,numbers...,"status"
    std::vector<std::string_view> fields;
    size_t start = 0;
    for (size_t k = 0; k < numbers + 2; ++k) {
      const size_t comma = row.find(',', start);
      if (comma == std::string_view::npos)
        fail("a row of " + std::to_string(numbers + 3) + " fields (run, seed, the columns, status) was expected");
      fields.push_back(row.substr(start, comma - start));
      start = comma + 1;
    }
    const std::string_view status = row.substr(start);
    size_t index = 0;
    const auto [index_end, index_error] = std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), index);
    if (index_error != std::errc() || index_end != fields[0].data() + fields[0].size() || fields[0].empty() ||
        fields[0][0] == '+')
      fail("the run '" + std::string(fields[0]) + "' is not a run index (digits)");
    if (index < begin || index >= end)
      fail("run " + std::to_string(index) + " is not one of the runs merged, " + std::to_string(begin) + " to " +
           std::to_string(end - 1));
    std::string& where = from[index - begin];
    if (!where.empty()) fail("run " + std::to_string(index) + " is also at " + where);
    SweepRun& run = outcome.runs[index - begin];
    const std::string what = "run " + std::to_string(index) + "'s ";
    if (fields[1] != std::to_string(run.seed))
      fail(what + "seed is " + std::string(fields[1]) + "; this sweep gives it " + std::to_string(run.seed) +
           " (a shard of another sweep or seed?)");
    for (size_t c = 0; c < run.values.size(); ++c) {
      const std::string expected = SummaryNumber(run.values[c]);
      if (fields[2 + c] != expected)
        fail(what + outcome.parameter_columns[c] + " is " + std::string(fields[2 + c]) + "; this sweep gives it " +
             expected + " (a shard of another sweep or seed?)");
    }
    if (status.size() < 2 || status.front() != '"' || status.back() != '"' ||
        status.substr(1, status.size() - 2).find('"') != std::string_view::npos)
      fail(what + "status must be one quoted text, \"ok\" or \"failed: why\"");
    const std::string_view said = status.substr(1, status.size() - 2);
    run.outcome.ok = said == "ok";
    if (!run.outcome.ok && !said.starts_with("failed: "))
      fail(what + "status is " + std::string(status) + "; expected \"ok\" or \"failed: why\"");
    if (!run.outcome.ok) run.outcome.failure = std::string(said.substr(8));
    run.outcome.values.clear();
    for (size_t m = 0; m < outcome.metric_names.size(); ++m) {
      const std::string_view field = fields[2 + run.values.size() + m];
      double v = 0.0;
      const auto [end_ptr, error] = std::from_chars(field.data(), field.data() + field.size(), v);
      if (error != std::errc() || end_ptr != field.data() + field.size() || field.empty())
        fail(what + outcome.metric_names[m] + " is '" + std::string(field) + "', not a number");
      run.outcome.values.push_back(v);
    }
    where = loc.ToString();
  }
  if (line == 0) throw InputError(ErrorKind::kEmptyFile, SourceLoc{shard}, "the shard is empty; expected a summary");
  return stopped;
}

// The summary as a table of columns, for the MAT and HDF5 writers.
ColumnTable SummaryTable(const SweepOutcome& outcome) {
  ColumnTable table;
  table.names = {"run", "seed"};
  table.names.insert(table.names.end(), outcome.parameter_columns.begin(), outcome.parameter_columns.end());
  table.names.insert(table.names.end(), outcome.metric_names.begin(), outcome.metric_names.end());
  table.columns.assign(table.names.size(), {});
  for (const SweepRun& r : outcome.runs) {
    size_t c = 0;
    table.columns[c++].push_back(static_cast<double>(r.index));
    table.columns[c++].push_back(static_cast<double>(r.seed));
    for (double v : r.values) table.columns[c++].push_back(v);
    for (size_t m = 0; m < outcome.metric_names.size(); ++m)
      table.columns[c++].push_back(r.outcome.ok ? r.outcome.values[m] : NAN);
    table.status.push_back(r.outcome.ok ? "ok" : "failed: " + r.outcome.failure);
  }
  if (outcome.interrupted)
    table.stopped = "interrupted by " + SignalName(outcome.interrupted) + " after " +
                    std::to_string(outcome.runs.size()) + " of " + std::to_string(outcome.planned) + " runs";
  else
    table.stopped = outcome.in_progress;
  return table;
}

}  // namespace

SweepFormats CheckSweepFormats(const std::string& out, const std::string& format) {
  SweepFormats f;
  f.summary = CheckLogFormat(out, "");
  f.runs = CheckLogFormat(out, format.empty() ? f.summary : format);
  const auto is_mat = [](const std::string& x) { return x == "mat73" || x == "mat5"; };
  if (is_mat(f.summary) && is_mat(f.runs)) f.summary = f.runs;
  return f;
}

void WriteSweepSummary(const SweepOutcome& outcome, const std::string& path, const std::string& format) {
  if (format != "csv") return WriteColumnTable(SummaryTable(outcome), path, format);
  std::ostringstream out;
  out << std::setprecision(17) << SummaryHeader(outcome) << "\n";
  for (const SweepRun& r : outcome.runs) {
    out << r.index << ',' << r.seed;
    for (double v : r.values) out << ',' << v;
    for (size_t m = 0; m < outcome.metric_names.size(); ++m)
      out << ',' << (r.outcome.ok ? r.outcome.values[m] : NAN);
    std::string status = r.outcome.ok ? "ok" : "failed: " + r.outcome.failure;
    std::replace(status.begin(), status.end(), '"', '\'');
    std::replace(status.begin(), status.end(), '\n', ' ');
    out << ",\"" << status << "\"\n";
  }
  if (outcome.interrupted)
    out << "# stopped: interrupted by " << SignalName(outcome.interrupted) << " after " << outcome.runs.size()
        << " of " << outcome.planned << " runs\n";
  else if (!outcome.in_progress.empty())
    out << "# stopped: " << outcome.in_progress << "\n";
  WriteFileAtomically(path, out.str());
}

SweepOutcome MergeSweepShards(const SweepSpec& spec, const BlockRegistry& registry,
                              const std::vector<std::string>& shards, size_t begin, size_t end) {
  end = std::min(end, spec.runs);
  CheckRange(spec, begin, end);
  if (begin == end) throw InputError(ErrorKind::kOutOfRange, SourceLoc{"--runs"}, "the range is empty");
  const SweepPlan plan(spec, registry, "");
  SweepOutcome outcome = PlannedRuns(spec, plan, begin, end);
  std::vector<std::string> from(end - begin);
  std::string stopped;  // the first interrupted shard's, for the message
  for (const std::string& shard : shards) {
    const std::string said = ReadShard(shard, spec.base.file, outcome, from);
    if (stopped.empty() && !said.empty()) stopped = shard + " ends '# " + said + "'";
  }
  // Every run, once: the missing ones, as ranges.
  std::string missing;
  size_t count = 0, ranges = 0;
  for (size_t i = 0; i < from.size();) {
    if (!from[i].empty()) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < from.size() && from[j].empty()) ++j;
    count += j - i;
    if (++ranges <= 5) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(begin + i);
      if (j - i > 1) missing += " to " + std::to_string(begin + j - 1);
    }
    i = j;
  }
  if (count > 0)
    throw InputError(ErrorKind::kMissingKey, SourceLoc{spec.base.file},
                     "no shard holds run" + std::string(count > 1 ? "s " : " ") + missing +
                         (ranges > 5 ? ", ..." : "") + " (" + std::to_string(count) + " of " +
                         std::to_string(end - begin) + ")" + (stopped.empty() ? "" : "; " + stopped) +
                         "; run them with --runs A:B and merge again");
  return outcome;
}

void PrintSweepAggregate(const SweepOutcome& outcome, std::ostream& os) {
  os << outcome.runs.size() << " runs, " << outcome.failed() << " failed";
  if (outcome.seconds > 0.0) os << ", " << std::setprecision(3) << outcome.seconds << " s";
  os << "\n";
  os << std::left << std::setw(24) << "metric" << std::right << std::setw(14) << "mean" << std::setw(14)
     << "std" << std::setw(14) << "min" << std::setw(14) << "max" << std::setw(12) << "worst run" << "\n";
  std::vector<double> values;
  for (size_t m = 0; m < outcome.metric_names.size(); ++m) {
    double lo = INFINITY, hi = -INFINITY;
    size_t worst = 0;
    values.clear();
    for (const SweepRun& r : outcome.runs) {
      if (!r.outcome.ok) continue;
      const double v = r.outcome.values[m];
      values.push_back(v);
      lo = std::min(lo, v);
      if (v > hi) {
        hi = v;
        worst = r.index;
      }
    }
    const auto [mean, sd] = MeanAndStd(values);
    if (values.empty()) lo = hi = NAN;
    os << std::left << std::setw(24) << outcome.metric_names[m] << std::right << std::setprecision(6)
       << std::setw(14) << mean << std::setw(14) << sd << std::setw(14) << lo << std::setw(14) << hi
       << std::setw(12) << (values.empty() ? "-" : std::to_string(worst)) << "\n";
  }
}

}  // namespace blockflow
