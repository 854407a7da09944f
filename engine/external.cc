#include "blockflow/engine/external.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

extern char** environ;

namespace blockflow {

bool HaveProgram(const std::string& program) {
  if (program.empty()) return false;
  auto executable = [](const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
  };
  if (program.find('/') != std::string::npos) return executable(program);
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(start, end - start);
    if (executable((dir.empty() ? std::string(".") : dir) + "/" + program)) return true;
    start = end + 1;
  }
  return false;
}

ProgramResult RunProgram(const std::vector<std::string>& argv, const std::string& stdout_path) {
  ProgramResult result;
  if (argv.empty()) {
    result.error = "no program to run";
    return result;
  }
  int err_pipe[2];
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    result.error = std::string("cannot make a pipe: ") + std::strerror(errno);
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, stdout_path.empty() ? "/dev/null" : stdout_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0666);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(err_pipe[1]);
  if (spawned != 0) {
    ::close(err_pipe[0]);
    result.error = "cannot run " + argv[0] + ": " + std::strerror(spawned);
    return result;
  }
  constexpr size_t kMaxCaptured = 64 * 1024;
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(err_pipe[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (result.error.size() < kMaxCaptured)
      result.error.append(chunk, std::min<size_t>(static_cast<size_t>(n), kMaxCaptured - result.error.size()));
  }
  ::close(err_pipe[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      result.error += std::string("waiting for ") + argv[0] + ": " + std::strerror(errno);
      return result;
    }
  }
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
    // posix_spawnp reports a program it could not execute as exit code 127.
    if (result.exit_code == 127 && result.error.empty()) result.error = "cannot run " + argv[0];
  } else if (WIFSIGNALED(status)) {
    result.error += argv[0] + " was ended by signal " + std::to_string(WTERMSIG(status));
  }
  return result;
}

std::string GnuplotString(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '\\') out += "\\\\";
    else if (c == '"') out += "\\\"";
    else if (c == '`') out += "\\140";
    else if (u < 0x20 || u == 0x7f) out += ' ';
    else out += c;
  }
  out += '"';
  return out;
}

}  // namespace blockflow
