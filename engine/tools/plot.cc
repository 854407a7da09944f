#include "blockflow/engine/tools/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/units.h"

namespace blockflow {

namespace fs = std::filesystem;

bool HaveGnuplot() { return HaveProgram("gnuplot"); }

namespace {

std::string ReadWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The dash types of a panel's lines, in turn: solid, dotted, dash-dot,
// dash-dot-dot. Dashed (2) is the reference's alone, so that a line on top
// of its reference stays apart from it.
constexpr int kLineDashes[] = {1, 3, 4, 5};
constexpr int kReferenceDash = 2;

// The factor from SI to the unit the values are shown in.
double ScaleOf(const PlotRequest& r) {
  if (r.unit.empty()) return 1.0;
  std::string err;
  auto u = ParseUnit(r.unit, &err);
  if (!u) throw InputError(ErrorKind::kBadUnit, SourceLoc{"--unit"}, err);
  return 1.0 / u->factor;
}

bool InWindow(const PlotRequest& r, double t) { return !((r.from && t < *r.from) || (r.to && t > *r.to)); }

// The panels as drawn: the request's, or one of its signals.
std::vector<PlotPanel> PanelsOf(const PlotRequest& r) {
  if (!r.panels.empty()) return r.panels;
  return {{r.signals, r.ylabel, r.references}};
}

// The least value above 0 and the largest, over rows in the window; NAN
// when none is above 0.
struct PositiveRange {
  double least = NAN, most = NAN;
  void Add(double v) {
    if (!(v > 0) || !std::isfinite(v)) return;
    least = std::isnan(least) ? v : std::min(least, v);
    most = std::isnan(most) ? v : std::max(most, v);
  }
  bool empty() const { return std::isnan(least); }
  bool decades() const { return !empty() && std::log10(most / least) >= 2.0; }
};

// A column as the key names it: the label its log gives its channel
// (`log: labels:`), else its name.
std::string NameOf(const CsvTable& table, int column) {
  auto it = table.labels.find(table.columns[column]);
  return it != table.labels.end() ? it->second : table.columns[column];
}

// The key's title of the k-th line of the first run, or a --vs run's line.
std::string TitleOf(const PlotRequest& r, const std::string& column, size_t run, size_t index) {
  std::string title = index < r.legend.size() ? r.legend[index] : column;
  if (r.csv.size() > 1) {
    const std::string label = run < r.labels.size() ? r.labels[run] : fs::path(r.csv[run]).stem().string();
    title += " (" + label + ")";
  }
  return title;
}

// The names of the columns --steps names, in the first run's table.
std::vector<std::string> ForcedSteps(const PlotRequest& r, const CsvTable& table) {
  std::vector<std::string> columns;
  for (const std::string& s : r.steps)
    for (int c : ColumnsOf(table, s, r.csv[0])) columns.push_back(table.columns[c]);
  return columns;
}

// Refuses a --legend whose count is not the number of lines it names.
void CheckLegend(const PlotRequest& r, const std::vector<std::string>& first_run_columns) {
  if (r.legend.empty() || r.legend.size() == first_run_columns.size()) return;
  std::string names;
  for (size_t i = 0; i < first_run_columns.size(); ++i) names += (i ? ", " : "") + first_run_columns[i];
  throw InputError(ErrorKind::kBadValue, SourceLoc{"--legend"},
                   "give one --legend per line of the first run: the figure has " +
                       std::to_string(first_run_columns.size()) + " (" + names + "), got " +
                       std::to_string(r.legend.size()));
}

}  // namespace

bool HeldBetweenRows(const std::vector<double>& values) {
  bool changed = false, changed_last_row = false;
  for (size_t i = 1; i < values.size(); ++i) {
    const bool change = !(values[i] == values[i - 1]);  // NaN is a change
    if (change && changed_last_row) return false;
    changed = changed || change;
    changed_last_row = change;
  }
  return changed;
}

PlotFigure PlotFigureOf(const PlotRequest& r, const std::vector<CsvTable>& tables) {
  const std::vector<PlotPanel> panels = PanelsOf(r);
  const double scale = ScaleOf(r);
  const std::vector<std::string> forced = tables.empty() ? std::vector<std::string>{} : ForcedSteps(r, tables[0]);
  PlotFigure figure;
  std::vector<std::string> first_run_columns;  // for the legend
  PositiveRange times;
  for (size_t p = 0; p < panels.size(); ++p) {
    PlotPanelLines panel;
    panel.ylabel = !panels[p].ylabel.empty() ? panels[p].ylabel
                                             : "value" + (r.unit.empty() ? std::string() : " (" + r.unit + ")");
    PositiveRange values;
    const size_t legend_base = first_run_columns.size();  // the legend's first name for this panel
    int dash = 0;
    for (size_t k = 0; k < tables.size(); ++k) {
      const CsvTable& table = tables[k];
      int color = 0;
      auto add = [&](int column, bool reference, int reference_color) {
        PlotLine line;
        line.run = k;
        line.column = column;
        line.reference = reference;
        line.steps = HeldBetweenRows(table.data[column]) ||
                     std::find(forced.begin(), forced.end(), table.columns[column]) != forced.end();
        if (reference) {
          line.title = NameOf(table, column) + " (reference)";
          line.color = reference_color;
          line.dash = kReferenceDash;
          line.width = 1.5;
        } else {
          if (k == 0) first_run_columns.push_back(table.columns[column]);
          line.title = TitleOf(r, NameOf(table, column), k, legend_base + color);
          line.color = ++color;
          line.dash = kLineDashes[dash++ % std::size(kLineDashes)];
          line.width = k == 0 ? 2.0 : 1.0;
        }
        for (size_t row = 0; row < table.data[0].size(); ++row)
          if (InWindow(r, table.data[0][row])) values.Add(table.data[column][row] * scale);
        panel.lines.push_back(line);
      };
      for (const std::string& s : panels[p].signals)
        for (int c : ColumnsOf(table, s, r.csv[k])) add(c, false, 0);
      if (k != 0) continue;
      std::vector<int> references;
      for (const std::string& s : panels[p].references)
        for (int c : ColumnsOf(table, s, r.csv[k])) references.push_back(c);
      for (size_t i = 0; i < references.size(); ++i)
        add(references[i], true, references.size() == 1 ? 0 : static_cast<int>(i) + 1);
      for (double t : table.data[0])
        if (InWindow(r, t)) times.Add(t);
    }
    if (r.logy && values.empty())
      throw InputError(ErrorKind::kBadValue, SourceLoc{"--logy"},
                       "panel " + std::to_string(p + 1) + " has no value above 0 to draw on a log scale");
    panel.log_decades = values.decades();
    figure.panels.push_back(std::move(panel));
  }
  // The legend counts the first run's lines; the first panel is every
  // panel's legend, if they repeat it.
  CheckLegend(r, first_run_columns);
  if (r.logx && times.empty())
    throw InputError(ErrorKind::kBadValue, SourceLoc{"--logx"}, "no time above 0 to draw on a log scale");
  figure.time_decades = times.decades();
  return figure;
}

std::string PlotDataFile(const std::string& dir, size_t panel, size_t run) {
  return (fs::path(dir) / ("panel" + std::to_string(panel) + "_run" + std::to_string(run) + ".dat")).string();
}

namespace {

// `set logscale` and the tick labels of a log axis: 10^n over two decades
// or more (enhanced text), plain numbers over less.
std::string LogAxis(const char* axis, bool decades) {
  std::ostringstream gp;
  gp << "set logscale " << axis << " 10\n"
     << "set format " << axis << " " << GnuplotString(decades ? "10^{%L}" : "%h") << "\n"
     << "set m" << axis << "tics 10\n";
  return gp.str();
}

// The plot command of one panel: its lines, each a column of its run's
// data file.
std::string PlotCommandOf(const PlotPanelLines& panel, size_t p, const std::string& data_dir) {
  std::ostringstream gp;
  std::vector<int> next_column;  // per run: the data file's next column
  for (size_t i = 0; i < panel.lines.size(); ++i) {
    const PlotLine& line = panel.lines[i];
    if (next_column.size() <= line.run) next_column.resize(line.run + 1, 2);
    gp << (i ? ", " : "plot ") << GnuplotString(PlotDataFile(data_dir, p, line.run)) << " using 1:"
       << next_column[line.run]++ << " with " << (line.steps ? "steps" : "lines") << " lw " << line.width
       << " dt " << line.dash << " lc ";
    if (line.color == 0) gp << "rgb " << GnuplotString("black");
    else gp << line.color;
    gp << " title " << GnuplotString(line.title) << " noenhanced";
  }
  gp << "\n";
  return gp.str();
}

}  // namespace

std::string PlotScript(const PlotRequest& r, const PlotFigure& figure, const std::string& terminal,
                       const std::string& output, const std::string& data_dir) {
  const size_t n = figure.panels.size();
  std::ostringstream gp;
  // Enhanced text for the tick labels of log axes (10^{n}); every other
  // text is drawn as written, noenhanced: no subscripts for fig3_smc_leso.
  gp << "set terminal " << terminal << " size " << r.width << "," << r.height * static_cast<int>(n) << " enhanced"
     << (terminal == "svg" ? std::string() : " font " + GnuplotString("sans,10")) << "\n"
     << "set output " << GnuplotString(output) << "\n"
     << "set grid\nset key outside right\n";
  if (r.logx) gp << LogAxis("x", figure.time_decades);
  // Stacked panels share their margins, so that their time axes line up
  // whatever the width of their keys.
  if (n > 1)
    gp << "set lmargin at screen 0.09\nset rmargin at screen 0.72\n"
       << "set multiplot layout " << n << ",1"
       << (r.title.empty() ? std::string() : " title " + GnuplotString(r.title) + " noenhanced") << "\n";
  else if (!r.title.empty())
    gp << "set title " << GnuplotString(r.title) << " noenhanced\n";
  for (size_t p = 0; p < n; ++p) {
    const PlotPanelLines& panel = figure.panels[p];
    // The time axis is labelled once, under the last panel.
    gp << "set xlabel " << GnuplotString(p + 1 == n ? r.xlabel : "") << " noenhanced\n"
       << "set ylabel " << GnuplotString(panel.ylabel) << " noenhanced\n";
    if (r.logy) gp << LogAxis("y", panel.log_decades);
    gp << PlotCommandOf(panel, p, data_dir);
  }
  if (n > 1) gp << "unset multiplot\n";
  return gp.str();
}

namespace {

// Checks what needs no file: the request has signals, the figure's
// extension is known, the unit is; the terminal ("png" or "svg").
std::string CheckRequest(const PlotRequest& r) {
  bool any_signal = false;
  for (const PlotPanel& p : PanelsOf(r)) any_signal = any_signal || !p.signals.empty();
  if (r.csv.empty() || !any_signal)
    throw InputError(ErrorKind::kMissingKey, SourceLoc{}, "plot needs a CSV and at least one --signal or --panel");
  const std::string ext = fs::path(r.out).extension().string();
  if (ext != ".png" && ext != ".svg")
    throw InputError(ErrorKind::kBadValue, SourceLoc{"--out"}, "the figure must be .png or .svg, got '" + r.out + "'");
  ScaleOf(r);
  return ext.substr(1);
}

// Writes each panel's data file per run: time, then the run's lines.
void WriteDataFiles(const PlotRequest& r, const PlotFigure& figure, const std::vector<CsvTable>& tables,
                    const std::string& dir) {
  const double scale = ScaleOf(r);
  for (size_t p = 0; p < figure.panels.size(); ++p) {
    for (size_t k = 0; k < tables.size(); ++k) {
      std::vector<int> cols;
      for (const PlotLine& line : figure.panels[p].lines)
        if (line.run == k) cols.push_back(line.column);
      if (cols.empty()) continue;
      const std::string data = PlotDataFile(dir, p, k);
      std::ofstream out(data);
      out.precision(12);
      const CsvTable& table = tables[k];
      for (size_t row = 0; row < table.data[0].size(); ++row) {
        const double t = table.data[0][row];
        if (!InWindow(r, t)) continue;
        out << t;
        for (int c : cols) out << ' ' << table.data[c][row] * scale;
        out << '\n';
      }
      if (!out.flush()) throw std::runtime_error("cannot write the plot's data file " + data);
    }
  }
}

}  // namespace

void Plot(const PlotRequest& r) {
  const std::string terminal = CheckRequest(r);
  if (!HaveGnuplot()) throw std::runtime_error("gnuplot is not installed (Debian: apt-get install gnuplot-nox)");
  std::vector<CsvTable> tables(r.csv.size());
  for (size_t k = 0; k < r.csv.size(); ++k) {
    try {
      tables[k] = ReadCsv(r.csv[k]);
    } catch (const std::runtime_error& e) {
      throw InputError(ErrorKind::kBadValue, SourceLoc{r.csv[k]}, e.what());
    }
  }
  const PlotFigure figure = PlotFigureOf(r, tables);
  // gnuplot reads the data files and the script from our directory and
  // draws into it; the figure is then written to its place whole, every
  // write checked.
  TemporaryDirectory work("blockflow_plot");
  WriteDataFiles(r, figure, tables, work.path());
  const std::string output = work.File("figure." + terminal);
  const std::string script = work.File("plot.gp");
  auto draw = [&](const std::string& terminal_name) {
    std::ofstream(script) << PlotScript(r, figure, terminal_name, output, work.path());
    return RunProgram({"gnuplot", script});
  };
  ProgramResult result = draw(terminal == "png" ? "pngcairo" : "svg");
  // Without cairo: gnuplot's own png terminal.
  if (!result.ok() && terminal == "png") result = draw("png");
  std::error_code ec;
  if (!result.ok() || !fs::exists(output, ec) || fs::file_size(output, ec) == 0)
    throw std::runtime_error("gnuplot failed: " + result.error);
  WriteFileAtomically(r.out, ReadWhole(output));
}

}  // namespace blockflow
