// A full disk, in one process, for the tests of checked writes.
#pragma once

#include <sys/resource.h>

#include <csignal>

namespace blockflow::testing {

// Files beyond `bytes` cannot be written while it lives (RLIMIT_FSIZE).
// SIGXFSZ is ignored, so that a write past the limit fails with EFBIG
// instead of ending the test.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    previous_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_;
  void (*previous_)(int);
};

}  // namespace blockflow::testing
