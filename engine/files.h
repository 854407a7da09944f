// Reading files that may come from anyone, and writing files a user relies
// on (README.md, "Trust and safety", says what the program reads and
// writes).
//
// Reading: only regular files are read (a directory, a FIFO or a device is
// refused by name, and a FIFO is never waited on), and never more than a
// stated number of bytes.
//
// Writing: a file that is written whole (a summary, an overlay, a golden
// CSV, a JUnit report) goes to a temporary file beside it, is flushed and
// closed, each step checked, and is then renamed over the target, so that a
// failure leaves the old file as it was (after git's lockfile.c). A target
// that exists and is not a regular file (/dev/null, /dev/full, a terminal)
// is written in place, every write checked. Every failure is a WriteError
// whose message is "could not write FILE: reason".
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace blockflow {

// A write that failed: "could not write FILE: reason".
class WriteError : public std::runtime_error {
 public:
  WriteError(const std::string& path, const std::string& reason);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// What reading a file gave.
struct FileText {
  enum class Problem {
    kNone,
    kMissing,     // no such file
    kDirectory,   // a directory, not a file
    kNotRegular,  // a FIFO, a device, a socket
    kTooLarge,    // more than the limit
    kUnreadable,  // permissions, an I/O error
  };
  Problem problem = Problem::kNone;
  std::string text;
  // Why it could not be read, naming the file: "'x' is a directory, not a
  // file", "'x' is a character device, not a regular file", ...
  std::string message;
  bool ok() const { return problem == Problem::kNone; }
};

// Reads a regular file of at most `max_bytes` bytes. The file is opened
// without blocking (a FIFO never stalls the program) and checked to be a
// regular file before anything is read from it; reading stops as soon as
// more than `max_bytes` have come (a file that grows).
FileText ReadRegularFile(const std::string& path, size_t max_bytes);

// "a directory", "a FIFO", "a character device", ... or "" for a regular
// file or one that does not exist.
std::string DescribeFileType(const std::string& path);

// Writes `content` to `path` as described above (temporary file and
// rename). Creates the parent directories. Throws WriteError.
void WriteFileAtomically(const std::string& path, std::string_view content);

// True when both paths name the same existing file (device and inode).
bool SameFile(const std::string& a, const std::string& b);

// Throws WriteError when `output` is one of `inputs` (the same file, by
// device and inode), so that `--out diagram.yaml` never replaces a diagram
// with its log.
void RefuseToOverwriteInput(const std::string& output, const std::vector<std::string>& inputs);
// What a command does before it writes `output` ("-": standard output,
// nothing to do): RefuseToOverwriteInput, then makes its directory.
// Throws WriteError.
void PrepareOutputFile(const std::string& output, const std::vector<std::string>& inputs);

// True when `path`, with every symbolic link of it that exists resolved, is
// `dir` or lies under it.
bool PathIsInside(const std::string& path, const std::string& dir);

// The absolute, normalised form of a path, for messages ("wrote /abs/x").
std::string AbsolutePath(const std::string& path);

// A directory of its own under the system's temporary directory, made by
// mkdtemp (so no other process can have chosen its name), and removed with
// everything in it when the object goes. For the data and script files of
// the external programs (gnuplot, dot).
class TemporaryDirectory {
 public:
  // "blockflow_plot" gives /tmp/blockflow_plot_XXXXXX. Throws WriteError.
  explicit TemporaryDirectory(const std::string& prefix);
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  const std::string& path() const { return path_; }
  // The path of a file in it.
  std::string File(const std::string& name) const;

 private:
  std::string path_;
};

}  // namespace blockflow
