// A file written through a library that opens it by name (libmatio,
// libhdf5): it is written as a temporary file beside the target, which is
// renamed over the target when it is complete, so that a failure leaves the
// old file as it was and a reader never sees half a file (after git's
// lockfile.c, as engine/files.h writes whole files).
#pragma once

#include <mutex>
#include <string>

namespace blockflow {

class OutputFile {
 public:
  // Creates the empty temporary file ".NAME.tmp-PID-N" beside `path`.
  // Throws WriteError when `path` is a directory or another kind of file
  // that is not a regular one, or when the temporary file cannot be made.
  explicit OutputFile(const std::string& path);
  // Removes the temporary file unless Commit() renamed it.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temp() const { return temp_; }
  // Renames the temporary file over the target. Throws WriteError.
  void Commit();
  // Removes the temporary file now (a failed write).
  void Abandon();

 private:
  std::string path_;
  std::string temp_;
  bool done_ = false;
};

// libhdf5 as Debian builds it, and libmatio's v7.3 files through it, may
// not be called from two threads at once: every call into either library
// holds this lock.
std::mutex& LogLibraryMutex();

}  // namespace blockflow
