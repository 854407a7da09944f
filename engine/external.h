// Running the external programs blockflow draws with (gnuplot, Graphviz's
// dot), without a shell: a program is found on PATH and started with an
// argument vector, and text from a file reaches it only as data files or
// through the one tested quoting function of its language.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace blockflow {

// True when `program` is an executable file on PATH (looked up by hand: no
// shell is run).
bool HaveProgram(const std::string& program);

struct ProgramResult {
  int exit_code = -1;  // -1: it could not be started, or a signal ended it
  std::string error;   // what it printed on stderr (at most 64 KiB), or why it did not run
  bool ok() const { return exit_code == 0; }
};

// Runs argv[0] (looked up on PATH) with `argv`, standard input from
// /dev/null, standard output to `stdout_path` (or /dev/null when empty) and
// standard error captured. No shell is involved: no argument is ever parsed
// as a command. Waits for it to end.
ProgramResult RunProgram(const std::vector<std::string>& argv, const std::string& stdout_path = "");

// `text` as a gnuplot string literal that gnuplot reads back as exactly
// that text (as far as gnuplot can print it): single-quoted, since gnuplot
// substitutes backquoted commands and expands @macros inside double quotes
// but not inside single quotes; a quote is doubled (''); a line break or
// another control character, which would end the command, becomes a
// space.
std::string GnuplotString(std::string_view text);

}  // namespace blockflow
