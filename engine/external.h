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
// that text: double-quoted, with a backslash and a double quote escaped
// (\\ and \"), a backquote written as the octal escape \140 (gnuplot runs
// `commands` on the raw line before it reads strings, so no backquote may
// appear as one; macros, @name, are not expanded inside quotes), and a line
// break or another control character, which would end the command, as a
// space. Single quotes would need a quote doubled, which gnuplot 5.4
// misreads where two doubled quotes meet.
std::string GnuplotString(std::string_view text);

}  // namespace blockflow
