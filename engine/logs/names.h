// The names a log file gives its variables (docs/outputs.md): the signals
// of a row of columns, MATLAB identifiers for a MAT file and HDF5 link
// names, each built by one tested function from the columns' text, which
// comes from the diagram file and may be anything.
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace blockflow {

// One logged signal: a port whose columns are "NAME[0]".."NAME[width-1]",
// consecutive in the row; a column not of that form is a signal of its own
// of width 1, named by the whole column.
struct LoggedSignal {
  std::string name;  // "plant.angles"
  int first = 0;     // its first column
  int width = 1;
};

// The signals of a row, in order.
std::vector<LoggedSignal> GroupSignals(const std::vector<std::string>& columns);

// MATLAB's longest identifier (namelengthmax).
inline constexpr size_t kMatlabNameMax = 63;

// A valid MATLAB identifier for `text`, as matlab.lang.makeValidName would
// give: every run of characters other than ASCII letters, digits and '_'
// (a UTF-8 sequence is such characters) becomes one '_', a name that does
// not start with a letter or is a keyword gets an 'x' in front, and the
// result is cut to 63 characters. "plant.angles" -> "plant_angles",
// "a-b.c d" -> "a_b_c_d", "1st" -> "x1st", "end" -> "xend".
std::string MatlabIdentifier(std::string_view text);

// Gives distinct MATLAB identifiers: a name already given gets "_2", "_3",
// ... (its stem cut so that the whole stays within 63 characters).
class MatlabNames {
 public:
  // Names that must not be given (the file's own variables).
  explicit MatlabNames(std::set<std::string> reserved = {}) : used_(std::move(reserved)) {}
  std::string Unique(std::string_view text);

 private:
  std::set<std::string> used_;
};

// An HDF5 link name for `text` that round-trips: '%', '/' and NUL become "%25",
// "%2F" and "%00", and a name HDF5 or the file's own layout gives a meaning to
// ("", ".", "..", "t") has its first character escaped ("" -> "%"). The
// mapping is one to one, so no two signals clash.
std::string Hdf5LinkName(std::string_view text);

}  // namespace blockflow
