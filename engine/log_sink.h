// Where logged signals go: a sink receives one row per logged major step.
//
// Sinks must not allocate in Record() in steady state: the CSV sink formats
// into a buffer it owns, the memory sink writes into reserved storage.
#pragma once

#include <memory>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace blockflow {

class LogSink {
 public:
  virtual ~LogSink() = default;
  // Called once before the first row, with the column names after "t".
  virtual void Begin(const std::vector<std::string>& columns) = 0;
  virtual void Record(double t, const double* values, int n) = 0;
  // Called once at the end. `failure` is empty on success, else why the
  // run stopped. Everything recorded must be durable after Finish.
  virtual void Finish(std::string_view failure) = 0;
};

// Streams CSV: header "t,<columns>", one line per row, numbers with 17
// significant digits; a run that stops early adds a last "# stopped: ..."
// line (a failure, or "interrupted by SIGINT at t = ..."). Rows go to the
// file whole: they are gathered in a buffer that is written, with one
// write(2), only up to the end of a row, so that even a killed process
// leaves no torn number that still parses. Every write is checked; a
// failure (a full disk, an I/O error) throws WriteError ("could not write
// FILE: reason"), and a write cut short is cut back to the last whole row.
//
// The file is locked (flock, advisory) while it is written, so that two
// blockflow processes never write one file at once: the second is refused.
class CsvSink final : public LogSink {
 public:
  // Writes to `path` ("-" is standard output). Throws WriteError if the
  // file cannot be opened or is being written by another process.
  explicit CsvSink(const std::string& path);
  ~CsvSink() override;
  CsvSink(const CsvSink&) = delete;
  CsvSink& operator=(const CsvSink&) = delete;

  // Names for channels, by column ("plant.angles[0]" -> "roll"): Begin
  // writes those of its columns in a first line "# labels: col=name,...".
  // A name holds no ',', '=' or line end (the loader's rule).
  void SetLabels(std::map<std::string, std::string> labels) { labels_ = std::move(labels); }

  void Begin(const std::vector<std::string>& columns) override;
  void Record(double t, const double* values, int n) override;
  void Finish(std::string_view failure) override;

 private:
  // Writes the buffered rows; throws WriteError.
  void Flush();
  void Append(std::string_view text);

  std::string path_;
  int fd_ = -1;
  bool owns_ = false;
  bool failed_ = false;
  bool regular_ = false;      // a regular file (not a pipe or a device)
  size_t written_ = 0;        // bytes of whole rows in the file
  std::vector<char> buffer_;  // whole rows waiting to be written
  size_t used_ = 0;
  size_t row_capacity_ = 0;   // the longest row
  std::map<std::string, std::string> labels_;
};

// Keeps rows in memory, for tests, the tuner and `blockflow test`.
class MemorySink final : public LogSink {
 public:
  // Reserves room for this many rows, so that recording does not allocate.
  explicit MemorySink(size_t expected_rows = 0) : expected_rows_(expected_rows) {}

  void Begin(const std::vector<std::string>& columns) override;
  void Record(double t, const double* values, int n) override;
  void Finish(std::string_view failure) override { failure_ = failure; }

  const std::vector<std::string>& columns() const { return columns_; }
  size_t num_rows() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  double value(size_t row, size_t column) const {
    return values_[row * columns_.size() + column];
  }
  // Every row, row-major (num_rows() x columns().size()).
  const std::vector<double>& values() const { return values_; }
  // Column index by name ("plant.angles[0]"), or -1.
  int FindColumn(std::string_view name) const;
  // One column over all rows.
  std::vector<double> Column(size_t column) const;
  const std::string& failure() const { return failure_; }

 private:
  size_t expected_rows_;
  std::vector<std::string> columns_;
  std::vector<double> times_;
  std::vector<double> values_;
  std::string failure_;
};

// Receives the zero crossings of a run (Simulator::SetEventLog), as they happen.
class EventSink {
 public:
  virtual ~EventSink() = default;
  // Block `block`'s function `function` crossed zero at t, rising (+1) or
  // falling (-1).
  virtual void Event(double t, const std::string& block, int function, int direction) = 0;
};

// Zero-crossing events as CSV text, "t,block,function,direction" then one
// line an event (t with 17 significant digits), kept in memory for the
// caller to write (WriteFileAtomically) when the run ends, failed or not.
class EventCsv final : public EventSink {
 public:
  EventCsv();
  void Event(double t, const std::string& block, int function, int direction) override;
  const std::string& text() const { return text_; }
  long count() const { return count_; }

 private:
  std::string text_;
  long count_ = 0;
};

// Passes every row to two sinks.
class TeeSink final : public LogSink {
 public:
  TeeSink(LogSink& a, LogSink& b) : a_(a), b_(b) {}
  void Begin(const std::vector<std::string>& columns) override {
    a_.Begin(columns);
    b_.Begin(columns);
  }
  void Record(double t, const double* values, int n) override {
    a_.Record(t, values, n);
    b_.Record(t, values, n);
  }
  void Finish(std::string_view failure) override {
    a_.Finish(failure);
    b_.Finish(failure);
  }

 private:
  LogSink& a_;
  LogSink& b_;
};

}  // namespace blockflow
