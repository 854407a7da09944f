#include "blockflow/engine/log_sink.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "blockflow/engine/files.h"

namespace blockflow {

namespace {
constexpr int kDigits = 17;
constexpr size_t kMaxNumberChars = 32;
constexpr size_t kBufferBytes = size_t{1} << 16;

// Appends a number with 17 significant digits (like printf's %.17g).
char* PutNumber(char* p, double v) {
  auto r = std::to_chars(p, p + kMaxNumberChars, v, std::chars_format::general, kDigits);
  return r.ptr;
}
}  // namespace

CsvSink::CsvSink(const std::string& path) : path_(path == "-" ? "standard output" : path) {
  if (path == "-") {
    fd_ = STDOUT_FILENO;
  } else {
    // Not O_TRUNC: a file another process is writing is refused before it
    // is touched; it is emptied once the lock is held.
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) throw WriteError(path, std::strerror(errno));
    owns_ = true;
    struct stat st;
    if (::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode)) {
      regular_ = true;
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        ::close(fd_);
        fd_ = -1;
        throw WriteError(path, err == EWOULDBLOCK ? "another process is writing it"
                                                  : std::strerror(err));
      }
      if (::ftruncate(fd_, 0) != 0) {
        const int err = errno;
        ::close(fd_);
        fd_ = -1;
        throw WriteError(path, std::strerror(err));
      }
    }
  }
  buffer_.resize(kBufferBytes);
}

CsvSink::~CsvSink() {
  // Rows not yet written are written; a failure here cannot be reported.
  if (!failed_ && used_ > 0) {
    try {
      Flush();
    } catch (const WriteError&) {
    }
  }
  if (owns_ && fd_ >= 0) ::close(fd_);
}

void CsvSink::Flush() {
  if (failed_) throw WriteError(path_, "an earlier write failed");
  const char* p = buffer_.data();
  size_t left = used_;
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = n < 0 ? std::strerror(errno) : "nothing was written";
      failed_ = true;
      used_ = 0;
      // A write cut short (a disk that filled in the middle of it) leaves
      // part of a row: the file is cut back to the last whole row.
      if (regular_) (void)::ftruncate(fd_, static_cast<off_t>(written_));
      throw WriteError(path_, reason);
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  written_ += used_;
  used_ = 0;
}

void CsvSink::Append(std::string_view text) {
  if (used_ + text.size() > buffer_.size()) {
    Flush();
    if (text.size() > buffer_.size()) buffer_.resize(text.size());
  }
  std::memcpy(buffer_.data() + used_, text.data(), text.size());
  used_ += text.size();
}

void CsvSink::Begin(const std::vector<std::string>& columns) {
  std::string named;
  for (const std::string& c : columns) {
    auto it = labels_.find(c);
    if (it != labels_.end()) named += (named.empty() ? "" : ",") + c + "=" + it->second;
  }
  if (!named.empty()) Append("# labels: " + named + "\n");
  std::string header = "t";
  for (const std::string& c : columns) header += "," + c;
  header += '\n';
  Append(header);
  row_capacity_ = (columns.size() + 1) * (kMaxNumberChars + 1) + 2;
  if (buffer_.size() < 2 * row_capacity_) buffer_.resize(2 * row_capacity_);
}

void CsvSink::Record(double t, const double* values, int n) {
  // The row is formatted in place; the buffer is written first when the
  // row might not fit, so that a write always ends on a row boundary.
  if (used_ + row_capacity_ > buffer_.size()) Flush();
  char* const start = buffer_.data() + used_;
  char* p = PutNumber(start, t);
  for (int i = 0; i < n; ++i) {
    *p++ = ',';
    p = PutNumber(p, values[i]);
  }
  *p++ = '\n';
  used_ += static_cast<size_t>(p - start);
}

void CsvSink::Finish(std::string_view failure) {
  if (failed_) return;
  if (!failure.empty()) {
    std::string text(failure);
    for (char& c : text)
      if (c == '\n' || c == '\r') c = ' ';
    Append("# stopped: " + text + "\n");
  }
  Flush();
}

void MemorySink::Begin(const std::vector<std::string>& columns) {
  columns_ = columns;
  times_.clear();
  values_.clear();
  times_.reserve(expected_rows_);
  values_.reserve(expected_rows_ * columns.size());
}

void MemorySink::Record(double t, const double* values, int n) {
  times_.push_back(t);
  values_.insert(values_.end(), values, values + n);
}

int MemorySink::FindColumn(std::string_view name) const {
  for (size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> MemorySink::Column(size_t column) const {
  std::vector<double> out(times_.size());
  for (size_t r = 0; r < times_.size(); ++r) out[r] = value(r, column);
  return out;
}

EventCsv::EventCsv() : text_("t,block,function,direction\n") {}

void EventCsv::Event(double t, const std::string& block, int function, int direction) {
  char number[32];
  std::snprintf(number, sizeof number, "%.17g", t);
  // Block ids are identifiers (docs/format.md): no comma or quote to escape.
  text_ += number;
  text_ += ',';
  text_ += block;
  text_ += ',' + std::to_string(function) + ',' + (direction > 0 ? "1" : "-1") + '\n';
  ++count_;
}

}  // namespace blockflow
