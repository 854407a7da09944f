#include "blockflow/engine/logs/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "blockflow/engine/files.h"

namespace blockflow {

namespace fs = std::filesystem;

OutputFile::OutputFile(const std::string& path) : path_(path) {
  const std::string kind = DescribeFileType(path);
  if (!kind.empty())
    throw WriteError(path, "it is " + kind + "; a log file is written as a regular file");
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  temp_ = (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                  std::to_string(counter++)))
              .string();
  const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw WriteError(path, std::strerror(errno));
  ::close(fd);
}

OutputFile::~OutputFile() { Abandon(); }

void OutputFile::Abandon() {
  if (done_) return;
  ::unlink(temp_.c_str());
  done_ = true;
}

void OutputFile::Commit() {
  if (done_) throw WriteError(path_, "the file was abandoned after a failed write");
  if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    Abandon();
    throw WriteError(path_, std::strerror(err));
  }
  done_ = true;
}

std::mutex& LogLibraryMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace blockflow
