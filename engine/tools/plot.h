// Time plots of logged signals through gnuplot (`blockflow plot`).
//
// Several signals, and the same signals from other runs (`--vs`), share one
// figure; the time axis is labelled in seconds, the value axis with the
// unit the values are shown in (`--unit deg` converts radians to degrees).
// gnuplot is called, not reimplemented: PNG (pngcairo when it has it) or
// SVG, by the output's extension.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace blockflow {

// One of several plots stacked on one figure, sharing the time axis.
struct PlotPanel {
  std::vector<std::string> signals;  // columns, or ports for all their columns
  std::string ylabel;
};

struct PlotRequest {
  std::vector<std::string> csv;      // the first is the main run; the rest are --vs runs
  std::vector<std::string> labels;   // one per csv (default: the file names)
  std::vector<std::string> signals;  // columns, or ports for all their columns
  std::string out;                   // .png or .svg
  std::string title;
  std::string ylabel;                // default: "value" and the unit
  std::string unit;                  // values are shown in this unit ("deg"), SI by default
  std::optional<double> from, to;
  // Stacked panels (gnuplot's multiplot), each with its signals and value
  // label; when empty, one panel of `signals` and `ylabel`.
  std::vector<PlotPanel> panels;
  std::string xlabel = "t (s)";      // the first column's label
  int width = 900, height = 500;     // height: of each panel
};

// Writes the figure; throws InputError for bad input (a missing column, an
// unknown unit or extension) and std::runtime_error when gnuplot is missing
// or fails.
void Plot(const PlotRequest& request);

// True when gnuplot can be run.
bool HaveGnuplot();

}  // namespace blockflow
