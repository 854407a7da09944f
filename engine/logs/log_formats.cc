#include "blockflow/engine/logs/log_formats.h"

#include <algorithm>
#include <filesystem>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/files.h"
#ifdef BLOCKFLOW_HAVE_MATIO
#include "blockflow/engine/logs/mat_sink.h"
#endif
#ifdef BLOCKFLOW_HAVE_HDF5
#include "blockflow/engine/logs/hdf5_sink.h"
#endif
#include "blockflow/engine/logs/table_writers.h"

namespace blockflow {

namespace fs = std::filesystem;

namespace {

std::string KnownList() {
  std::string list;
  for (const std::string& f : KnownLogFormats()) list += (list.empty() ? "" : ", ") + f;
  return list;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The formats this build writes, for a message.
std::string WrittenList() {
  std::string list = "csv";
  if (HaveMatSupport()) list += ", mat73, mat5";
  if (HaveHdf5Support()) list += ", h5";
  return list;
}

// Throws InputError when this build cannot write `format`; `where` is what
// chose it ("--out" by the extension, "--format").
void RequireSupport(const std::string& format, const std::string& where) {
  const bool mat = format == "mat73" || format == "mat5";
  if (mat && !HaveMatSupport())
    throw InputError(ErrorKind::kBadValue, SourceLoc{where},
                     "this build of blockflow has no MAT support: install Debian's libmatio-dev and "
                     "configure it again (this build writes " + WrittenList() + ")");
  if (format == "h5" && !HaveHdf5Support())
    throw InputError(ErrorKind::kBadValue, SourceLoc{where},
                     "this build of blockflow has no HDF5 support: install Debian's libhdf5-dev and "
                     "configure it again (this build writes " + WrittenList() + ")");
}

}  // namespace

const std::vector<std::string>& KnownLogFormats() {
  static const std::vector<std::string> formats = {"csv", "mat", "mat73", "mat5", "h5"};
  return formats;
}

std::string ResolveLogFormat(const std::string& path, const std::string& format) {
  if (!format.empty()) {
    const std::string f = Lower(format);
    if (f == "csv" || f == "mat73" || f == "mat5" || f == "h5") return f;
    if (f == "mat") return "mat73";
    if (f == "hdf5") return "h5";
    throw InputError(ErrorKind::kBadValue, SourceLoc{"--format"},
                     "unknown log format '" + format + "'; the formats are " + KnownList());
  }
  if (path == "-") return "csv";
  const std::string ext = Lower(fs::path(path).extension().string());
  if (ext.empty() || ext == ".csv") return "csv";  // "/dev/full", a FIFO: CSV as ever
  if (ext == ".mat") return "mat73";
  if (ext == ".h5" || ext == ".hdf5") return "h5";
  throw InputError(ErrorKind::kBadValue, SourceLoc{"--out"},
                   "cannot tell the log format of '" + path + "' from its extension '" + ext +
                       "': name a .csv, .mat, .h5 or .hdf5 file, or give --format (" + KnownList() + ")");
}

bool HaveMatSupport() {
#ifdef BLOCKFLOW_HAVE_MATIO
  return true;
#else
  return false;
#endif
}

bool HaveHdf5Support() {
#ifdef BLOCKFLOW_HAVE_HDF5
  return true;
#else
  return false;
#endif
}

std::string CheckLogFormat(const std::string& path, const std::string& format) {
  const std::string f = ResolveLogFormat(path, format);
  RequireSupport(f, format.empty() ? "--out" : "--format");
  return f;
}

std::unique_ptr<LogSink> MakeLogSink(const std::string& path, const std::string& format,
                                     const LogMetadata& meta) {
  const std::string f = CheckLogFormat(path, format);
  if (f == "csv") {
    auto csv = std::make_unique<CsvSink>(path);
    csv->SetLabels(meta.column_labels);
    return csv;
  }
  if (path == "-")
    throw InputError(ErrorKind::kBadValue, SourceLoc{"--out"},
                     "a " + f + " log cannot go to standard output; name a file");
#ifdef BLOCKFLOW_HAVE_MATIO
  if (f == "mat73") return std::make_unique<MatSink>(path, MatSink::Version::kMat73, meta);
  if (f == "mat5") return std::make_unique<MatSink>(path, MatSink::Version::kMat5, meta);
#endif
#ifdef BLOCKFLOW_HAVE_HDF5
  if (f == "h5") return std::make_unique<Hdf5Sink>(path, meta);
#endif
  throw InputError(ErrorKind::kBadValue, SourceLoc{"--format"}, "unknown log format '" + f + "'");
}

void WriteLogFile(const MemorySink& rows, const std::string& path, const std::string& format,
                  const LogMetadata& meta) {
  std::unique_ptr<LogSink> log = MakeLogSink(path, format, meta);
  log->Begin(rows.columns());
  std::vector<double> row(rows.columns().size());
  for (size_t r = 0; r < rows.num_rows(); ++r) {
    for (size_t c = 0; c < row.size(); ++c) row[c] = rows.value(r, c);
    log->Record(rows.times()[r], row.data(), static_cast<int>(row.size()));
  }
  log->Finish(rows.failure());
}

void WriteColumnTable(const ColumnTable& table, const std::string& path, const std::string& format) {
  const std::string f = CheckLogFormat(path, format);
  if (f == "csv")
    throw InputError(ErrorKind::kBadValue, SourceLoc{"--format"},
                     "WriteColumnTable writes MAT and HDF5 files; the CSV summary is the sweep's own");
#ifdef BLOCKFLOW_HAVE_MATIO
  if (f == "mat73" || f == "mat5") return WriteMatTable(table, path, f == "mat73");
#endif
#ifdef BLOCKFLOW_HAVE_HDF5
  if (f == "h5") return WriteHdf5Table(table, path);
#endif
}

}  // namespace blockflow
