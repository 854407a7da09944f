#include "blockflow/engine/tools/plot.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/external.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/study/metrics.h"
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

}  // namespace

void Plot(const PlotRequest& r) {
  std::vector<PlotPanel> panels = r.panels;
  if (panels.empty()) panels.push_back({r.signals, r.ylabel});
  bool any_signal = false;
  for (const PlotPanel& p : panels) any_signal = any_signal || !p.signals.empty();
  if (r.csv.empty() || !any_signal)
    throw InputError(ErrorKind::kMissingKey, SourceLoc{}, "plot needs a CSV and at least one --signal");
  const std::string ext = fs::path(r.out).extension().string();
  std::string terminal;
  if (ext == ".png") terminal = "png";
  else if (ext == ".svg") terminal = "svg";
  else throw InputError(ErrorKind::kBadValue, SourceLoc{"--out"}, "the figure must be .png or .svg, got '" + r.out + "'");
  double scale = 1.0;
  if (!r.unit.empty()) {
    std::string err;
    auto u = ParseUnit(r.unit, &err);
    if (!u) throw InputError(ErrorKind::kBadUnit, SourceLoc{"--unit"}, err);
    scale = 1.0 / u->factor;
  }
  if (!HaveGnuplot()) throw std::runtime_error("gnuplot is not installed (Debian: apt-get install gnuplot-nox)");

  std::vector<CsvTable> tables(r.csv.size());
  for (size_t k = 0; k < r.csv.size(); ++k) {
    try {
      tables[k] = ReadCsv(r.csv[k]);
    } catch (const std::runtime_error& e) {
      throw InputError(ErrorKind::kBadValue, SourceLoc{r.csv[k]}, e.what());
    }
  }
  // One data file per panel and run, with the chosen columns scaled;
  // gnuplot reads them. Every string gnuplot sees (file names, titles,
  // labels: text from the CSV files and the command line) is quoted by
  // GnuplotString, so none of it is ever run.
  TemporaryDirectory work("blockflow_plot");
  std::vector<std::string> plot_lines;
  for (size_t p = 0; p < panels.size(); ++p) {
    std::ostringstream plots;
    int series = 0;
    for (size_t k = 0; k < tables.size(); ++k) {
      const CsvTable& table = tables[k];
      std::vector<int> cols;
      for (const std::string& s : panels[p].signals)
        for (int c : ColumnsOf(table, s, r.csv[k])) cols.push_back(c);
      const std::string data = work.File("panel" + std::to_string(p) + "_run" + std::to_string(k) + ".dat");
      std::ofstream out(data);
      out.precision(12);
      for (size_t row = 0; row < table.data[0].size(); ++row) {
        const double t = table.data[0][row];
        if ((r.from && t < *r.from) || (r.to && t > *r.to)) continue;
        out << t;
        for (int c : cols) out << ' ' << table.data[c][row] * scale;
        out << '\n';
      }
      if (!out.flush()) throw std::runtime_error("cannot write the plot's data file " + data);
      const std::string label = k < r.labels.size() ? r.labels[k] : fs::path(r.csv[k]).stem().string();
      for (size_t j = 0; j < cols.size(); ++j) {
        plots << (series++ ? ", " : "") << GnuplotString(data) << " using 1:" << j + 2 << " with lines lw "
              << (k == 0 ? 2 : 1) << " dt " << (k == 0 ? 1 : 2) << " lc " << j + 1 << " title "
              << GnuplotString(table.columns[cols[j]] + (r.csv.size() > 1 ? " (" + label + ")" : ""));
      }
    }
    plot_lines.push_back(plots.str());
  }
  // gnuplot draws into our directory; the figure is then written to its
  // place whole, every write checked.
  const std::string figure = work.File(terminal == "png" ? "figure.png" : "figure.svg");
  auto script_for = [&](const std::string& terminal_name) {
    std::ostringstream gp;
    const int height = r.height * static_cast<int>(panels.size());
    gp << "set terminal " << terminal_name << " size " << r.width << "," << height
       << (terminal == "png" ? " font 'sans,10'" : "") << "\n"
       << "set output " << GnuplotString(figure) << "\n"
       // Names are shown as written: no subscripts for fig3_smc_leso.
       << "set termoption noenhanced\n"
       << "set grid\nset key outside right\n";
    // Stacked panels share their margins, so that their time axes line up
    // whatever the width of their keys.
    if (panels.size() > 1)
      gp << "set lmargin at screen 0.09\nset rmargin at screen 0.72\n"
         << "set multiplot layout " << panels.size() << ",1"
         << (r.title.empty() ? std::string() : " title " + GnuplotString(r.title)) << "\n";
    else if (!r.title.empty())
      gp << "set title " << GnuplotString(r.title) << "\n";
    for (size_t p = 0; p < panels.size(); ++p) {
      const std::string ylabel = !panels[p].ylabel.empty()
                                     ? panels[p].ylabel
                                     : "value" + (r.unit.empty() ? std::string() : " (" + r.unit + ")");
      // The time axis is labelled once, under the last panel.
      gp << "set xlabel " << GnuplotString(p + 1 == panels.size() ? r.xlabel : "") << "\n"
         << "set ylabel " << GnuplotString(ylabel) << "\n"
         << "plot " << plot_lines[p] << "\n";
    }
    if (panels.size() > 1) gp << "unset multiplot\n";
    return gp.str();
  };
  const std::string script = work.File("plot.gp");
  auto draw = [&](const std::string& terminal_name) {
    std::ofstream(script) << script_for(terminal_name);
    return RunProgram({"gnuplot", script});
  };
  ProgramResult result = draw(terminal == "png" ? "pngcairo" : "svg");
  // Without cairo: gnuplot's own png terminal.
  if (!result.ok() && terminal == "png") result = draw("png");
  std::error_code ec;
  if (!result.ok() || !fs::exists(figure, ec) || fs::file_size(figure, ec) == 0)
    throw std::runtime_error("gnuplot failed: " + result.error);
  WriteFileAtomically(r.out, ReadWhole(figure));
}

}  // namespace blockflow
