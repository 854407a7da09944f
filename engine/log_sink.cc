#include "engine/log_sink.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace blockflow {

namespace {
constexpr int kDigits = 17;
constexpr size_t kMaxNumberChars = 32;

// Appends a number with 17 significant digits (like printf's %.17g).
char* PutNumber(char* p, double v) {
  auto r = std::to_chars(p, p + kMaxNumberChars, v, std::chars_format::general, kDigits);
  return r.ptr;
}
}  // namespace

CsvSink::CsvSink(const std::string& path) {
  if (path == "-") {
    file_ = stdout;
  } else {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_)
      throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    owns_ = true;
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
  }
}

CsvSink::~CsvSink() {
  if (owns_ && file_) std::fclose(file_);
}

void CsvSink::Begin(const std::vector<std::string>& columns) {
  std::fputs("t", file_);
  for (const std::string& c : columns) {
    std::fputc(',', file_);
    std::fputs(c.c_str(), file_);
  }
  std::fputc('\n', file_);
  line_.assign((columns.size() + 1) * (kMaxNumberChars + 1) + 2, '\0');
}

void CsvSink::Record(double t, const double* values, int n) {
  char* p = line_.data();
  p = PutNumber(p, t);
  for (int i = 0; i < n; ++i) {
    *p++ = ',';
    p = PutNumber(p, values[i]);
  }
  *p++ = '\n';
  std::fwrite(line_.data(), 1, static_cast<size_t>(p - line_.data()), file_);
}

void CsvSink::Finish(std::string_view failure) {
  if (!failure.empty()) {
    std::string text(failure);
    for (char& c : text)
      if (c == '\n') c = ' ';
    std::fprintf(file_, "# stopped: %s\n", text.c_str());
  }
  std::fflush(file_);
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

}  // namespace blockflow
