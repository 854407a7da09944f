#include "blockflow/engine/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace blockflow {

namespace fs = std::filesystem;

WriteError::WriteError(const std::string& path, const std::string& reason)
    : std::runtime_error("could not write " + path + ": " + reason), path_(path) {}

namespace {

std::string TypeOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "";
}

// Closes a descriptor when it goes out of scope.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// Writes all of `data` to `fd`, retrying short writes and interruptions.
// Returns 0 or the errno of the failure.
int WriteAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return 0;
}

}  // namespace

std::string DescribeFileType(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return "";
  return TypeOf(st.st_mode);
}

FileText ReadRegularFile(const std::string& path, size_t max_bytes) {
  FileText out;
  auto fail = [&](FileText::Problem problem, std::string message) {
    out.problem = problem;
    out.message = std::move(message);
    out.text.clear();
    return out;
  };
  Fd file;
  // O_NONBLOCK: opening a FIFO for reading does not wait for a writer.
  file.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (file.fd < 0) {
    const int err = errno;
    if (err == ENOENT || err == ENOTDIR) return fail(FileText::Problem::kMissing, "cannot read '" + path + "': no such file");
    return fail(FileText::Problem::kUnreadable, "cannot read '" + path + "': " + std::strerror(err));
  }
  struct stat st;
  if (::fstat(file.fd, &st) != 0)
    return fail(FileText::Problem::kUnreadable, "cannot read '" + path + "': " + std::strerror(errno));
  if (S_ISDIR(st.st_mode))
    return fail(FileText::Problem::kDirectory, "'" + path + "' is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    return fail(FileText::Problem::kNotRegular,
                "'" + path + "' is " + TypeOf(st.st_mode) + ", not a regular file");
  auto too_large = [&](const std::string& size) {
    return fail(FileText::Problem::kTooLarge, "'" + path + "' is " + size +
                                                  " bytes; files here are limited to " +
                                                  std::to_string(max_bytes) + " bytes");
  };
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    return too_large(std::to_string(st.st_size));
  // The size may be wrong (a file in /proc says 0, a file that grows):
  // read in chunks, and stop once more than allowed has come.
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(file.fd, chunk, sizeof chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(FileText::Problem::kUnreadable, "cannot read '" + path + "': " + std::strerror(errno));
    }
    if (n == 0) break;
    out.text.append(chunk, static_cast<size_t>(n));
    if (out.text.size() > max_bytes) return too_large("more than " + std::to_string(max_bytes));
  }
  return out;
}

void WriteFileAtomically(const std::string& path, std::string_view content) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw WriteError(path, "cannot create its directory: " + ec.message());
  }
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) throw WriteError(path, "it is a directory");
    // A device or a FIFO the user named: written in place, never replaced.
    Fd file;
    file.fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (file.fd < 0) throw WriteError(path, std::strerror(errno));
    if (int err = WriteAll(file.fd, content.data(), content.size())) throw WriteError(path, std::strerror(err));
    const int fd = file.fd;
    file.fd = -1;
    if (::close(fd) != 0) throw WriteError(path, std::strerror(errno));
    return;
  }
  // The temporary file lives beside the target, so that the rename stays
  // on one filesystem and is atomic.
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string temp = (dir / ("." + target.filename().string() + ".tmp-" +
                                   std::to_string(::getpid()) + "-" + std::to_string(counter++)))
                               .string();
  Fd file;
  file.fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (file.fd < 0) throw WriteError(path, std::strerror(errno));
  auto abandon = [&](int err) {
    if (file.fd >= 0) ::close(file.fd);
    file.fd = -1;
    ::unlink(temp.c_str());
    throw WriteError(path, std::strerror(err));
  };
  if (int err = WriteAll(file.fd, content.data(), content.size())) abandon(err);
  const int fd = file.fd;
  file.fd = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw WriteError(path, std::strerror(err));
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw WriteError(path, std::strerror(err));
  }
}

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void PrepareOutputFile(const std::string& output, const std::vector<std::string>& inputs) {
  if (output == "-") return;
  RefuseToOverwriteInput(output, inputs);
  std::error_code ec;
  const std::filesystem::path path(output);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) throw WriteError(output, "cannot create its directory: " + ec.message());
}

void RefuseToOverwriteInput(const std::string& output, const std::vector<std::string>& inputs) {
  for (const std::string& input : inputs)
    if (SameFile(output, input))
      throw WriteError(output, "it is one of the inputs ('" + input +
                                   "'); choose another output file");
}

bool PathIsInside(const std::string& path, const std::string& dir) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  const fs::path d = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec) return false;
  auto pi = p.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++pi) {
    if (di->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

std::string AbsolutePath(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) return path;
  return p.lexically_normal().string();
}

TemporaryDirectory::TemporaryDirectory(const std::string& prefix) {
  std::error_code ec;
  const fs::path base = fs::temp_directory_path(ec);
  std::string pattern = ((ec ? fs::path("/tmp") : base) / (prefix + "_XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) throw WriteError(pattern, std::strerror(errno));
  path_ = pattern;
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TemporaryDirectory::File(const std::string& name) const {
  return (fs::path(path_) / name).string();
}

}  // namespace blockflow
