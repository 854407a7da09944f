// Time plots of logged signals through gnuplot (`blockflow plot`).
//
// Several signals, and the same signals from other runs (`--vs`), share one
// figure, or stacked panels of it (`--panel`); the time axis is labelled in
// seconds, the value axis with the unit the values are shown in (`--unit
// deg` converts radians to degrees). gnuplot is called, not reimplemented:
// PNG (pngcairo when it has it) or SVG, by the output's extension.
//
// How each line is drawn:
//   - a column held between rows (a discrete output logged more often than
//     its rate changes it: after its first change it never changes on two
//     rows in a row) is drawn as steps, the value held until the next row
//     that changes it; `--steps SIGNAL` draws a signal so whatever its rows
//     (a discrete output logged only at its own hits changes on every row);
//   - every line of a panel has its own dash type (solid, dotted,
//     dash-dot, dash-dot-dot in turn) and, within a run, its own colour, so
//     that lines on top of each other stay apart; the lines
//     of a `--vs` run take the colours of the first run's and are thinner;
//   - a reference (`--reference COLUMN`, the first panel's) is dashed, as
//     no other line is: black
//     when it is one column, coloured like the panel's lines in order when
//     it is several (ref.y[i] beside plant.angles[i]);
//   - the key names a line by its column, or by `--legend` (one name per
//     line of the first run, in order); a `--vs` line adds its run's label;
//   - a log axis (`--logx`, `--logy`) labels powers of ten as 10^n when it
//     spans two decades or more, and plain numbers (%h) when it spans less.
// Every text gnuplot reads (file names, titles, labels, column names) is a
// string literal made by GnuplotString, drawn without enhanced-text markup.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "blockflow/engine/study/metrics.h"

namespace blockflow {

// One of several plots stacked on one figure, sharing the time axis.
struct PlotPanel {
  std::vector<std::string> signals;     // columns, or ports for all their columns
  std::string ylabel;
  std::vector<std::string> references;  // columns or ports of the first run, dashed
};

struct PlotRequest {
  std::vector<std::string> csv;      // the first is the main run; the rest are --vs runs
  std::vector<std::string> labels;   // one per csv (default: the file names)
  std::vector<std::string> signals;  // columns, or ports for all their columns
  std::vector<std::string> references;  // of the one panel of `signals`
  std::string out;                   // .png or .svg
  std::string title;
  std::string ylabel;                // default: "value" and the unit
  std::string unit;                  // values are shown in this unit ("deg"), SI by default
  std::optional<double> from, to;
  // Stacked panels (gnuplot's multiplot), each with its signals and value
  // label; when empty, one panel of `signals`, `ylabel` and `references`.
  std::vector<PlotPanel> panels;
  // The key's names of the first run's lines (references aside), in order
  // across the panels; when empty, the column names.
  std::vector<std::string> legend;
  // Signals drawn as steps whatever their rows (besides those held between
  // rows, which are found in the data).
  std::vector<std::string> steps;
  bool logx = false, logy = false;   // log axes: time, and the values of every panel
  std::string xlabel = "t (s)";      // the first column's label
  int width = 900, height = 500;     // height: of each panel
};

// One line of a figure: a column of one run's table.
struct PlotLine {
  size_t run = 0;          // its index in PlotRequest::csv
  int column = 0;          // its column in that run's table
  std::string title;       // in the key
  bool steps = false;      // held between rows: drawn as steps
  bool reference = false;  // a reference: dashed
  int color = 1;           // gnuplot's line colour index; 0 for black
  int dash = 1;            // gnuplot's dash type: 1 solid, 3 dotted, 4, 5; 2 (dashed) for a reference
  double width = 2.0;
};

struct PlotPanelLines {
  std::string ylabel;
  std::vector<PlotLine> lines;
  bool log_decades = false;  // with logy: the values span two decades or more
};

// What a figure draws, before any file is written.
struct PlotFigure {
  std::vector<PlotPanelLines> panels;
  bool time_decades = false;  // with logx: the times span two decades or more
};

// True when the values are held between rows: they change at least once,
// and never on two rows in a row.
bool HeldBetweenRows(const std::vector<double>& values);

// The lines of the request's figure, from the runs' tables (one per csv,
// in order). Throws InputError: a signal, reference or --steps entry that
// names no column; a --legend count that is not the number of lines; a log
// axis with no value above 0 to draw.
PlotFigure PlotFigureOf(const PlotRequest& request, const std::vector<CsvTable>& tables);

// The data file gnuplot reads for one panel and run: its time, then the
// panel's lines of that run in order, scaled to the request's unit.
std::string PlotDataFile(const std::string& dir, size_t panel, size_t run);

// The gnuplot script that draws `figure` (its data files in `data_dir`)
// into `output` with `terminal` ("pngcairo", "png" or "svg"). Every text in
// it is a string literal made by GnuplotString.
std::string PlotScript(const PlotRequest& request, const PlotFigure& figure, const std::string& terminal,
                       const std::string& output, const std::string& data_dir);

// Writes the figure; throws InputError for bad input (a missing column, an
// unknown unit or extension) and std::runtime_error when gnuplot is missing
// or fails.
void Plot(const PlotRequest& request);

// True when gnuplot can be run.
bool HaveGnuplot();

}  // namespace blockflow
