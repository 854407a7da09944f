// Log files in the formats analysis tools read (docs/outputs.md): CSV
// (engine/log_sink.h), MATLAB MAT (v7.3 or v5, through libmatio) and HDF5
// (through libhdf5), chosen by the file's extension or by name.
//
// A build without libmatio or libhdf5 still knows the formats: asking for
// one it lacks is an InputError that says which Debian package gives it.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "blockflow/engine/log_sink.h"

namespace blockflow {

// What a log file says besides its rows. Every field may be empty.
struct LogMetadata {
  std::string diagram_file;
  std::string diagram_name;
  std::string diagram_yaml;  // the diagram file's text, as read
  // Names for channels, by column ("plant.angles[0]" -> "roll"), as
  // CsvSink::SetLabels takes them.
  std::map<std::string, std::string> column_labels;
  // A unit per column, when one is known ("plant.angles[0]" -> "rad").
  // Ports declare no units today (engine/descriptor.h), so the CLI leaves
  // this empty and the files carry no unit.
  std::map<std::string, std::string> column_units;
};

// The format names: "csv", "mat" (= "mat73"), "mat73", "mat5", "h5".
const std::vector<std::string>& KnownLogFormats();

// The format of `path` when `format` is "" (by its extension: .csv, .mat,
// .h5 or .hdf5; "-" and a name without an extension, such as /dev/full,
// are CSV), else `format` itself, normalised ("mat" ->
// "mat73", "hdf5" -> "h5"). Throws InputError (ErrorKind::kBadValue) that
// names an unknown format or extension and the known ones.
std::string ResolveLogFormat(const std::string& path, const std::string& format);

// ResolveLogFormat, and an InputError when this build cannot write that
// format (it was configured without libmatio or libhdf5), naming the
// Debian package that gives it: what a command checks before it runs.
std::string CheckLogFormat(const std::string& path, const std::string& format);

// Whether this build writes MAT / HDF5 files.
bool HaveMatSupport();
bool HaveHdf5Support();

// A sink that writes `path` in `format` (as ResolveLogFormat takes it).
// Throws InputError for an unknown format or one this build lacks, and
// WriteError when the file cannot be written (checked now, before a run).
std::unique_ptr<LogSink> MakeLogSink(const std::string& path, const std::string& format,
                                     const LogMetadata& meta);

// Writes rows kept in memory (a finished run's, with its failure) to
// `path` through MakeLogSink: what `--save-runs` does for each run of a
// sweep, and what a caller holding a result saves. Throws as MakeLogSink
// and the sink's Record and Finish do.
void WriteLogFile(const MemorySink& rows, const std::string& path, const std::string& format,
                  const LogMetadata& meta);

// A table of named columns, one row per run: a sweep's summary.
struct ColumnTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[i] has one value per row
  std::vector<std::string> status;           // one per row: "ok", "failed: ..."
  std::string stopped;                       // why the table ends early, or ""
};

// Writes the table whole, as a temporary file renamed over `path`: in
// "csv" as a sweep summary is (header, 17 digits, quoted status); in
// "mat73"/"mat5" one column vector per column plus `status` (a cell of
// strings) and `columns` (the original names); in "h5" one dataset per
// column plus /status. Throws InputError or WriteError as MakeLogSink.
void WriteColumnTable(const ColumnTable& table, const std::string& path, const std::string& format);

}  // namespace blockflow
