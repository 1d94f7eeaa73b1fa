#include "io/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace swish::io {

std::string find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

namespace {
// argv as posix_spawn takes it: pointers into a copy that lives as long as this.
class CArgs {
 public:
  explicit CArgs(const std::vector<std::string>& argv) : own_(argv) {
    for (std::string& a : own_) ptrs_.push_back(a.data());
    ptrs_.push_back(nullptr);
  }
  char* const* data() { return ptrs_.data(); }

 private:
  std::vector<std::string> own_;
  std::vector<char*> ptrs_;
};

std::runtime_error cannot_start(const std::string& program, int err) {
  return std::runtime_error("cannot start " + program + ": " + std::strerror(err));
}
}  // namespace

pid_t spawn(const std::vector<std::string>& argv, const std::string& stdout_file, const std::string& stderr_file,
            const std::vector<std::string>& env) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!stdout_file.empty())
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (!stderr_file.empty())
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  CArgs args(argv);
  std::vector<char*> envp;
  std::vector<std::string> extra(env);
  for (char** e = environ; *e; ++e) {
    bool replaced = false;
    for (const std::string& x : env) replaced |= std::strncmp(*e, x.c_str(), x.find('=') + 1) == 0;
    if (!replaced) envp.push_back(*e);
  }
  for (std::string& x : extra) envp.push_back(x.data());
  envp.push_back(nullptr);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, argv.at(0).c_str(), &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw cannot_start(argv[0], err);
  return pid;
}

pid_t spawn_child(const std::vector<std::string>& argv, const ChildIo& io) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (io.in >= 0) posix_spawn_file_actions_adddup2(&actions, io.in, STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  if (io.err >= 0) posix_spawn_file_actions_adddup2(&actions, io.err, STDERR_FILENO);
  if (io.fd3 >= 0) posix_spawn_file_actions_adddup2(&actions, io.fd3, 3);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  if (io.own_group) {
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
    posix_spawnattr_setpgroup(&attr, 0);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
  }
  CArgs args(argv);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, argv.at(0).c_str(), &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (err != 0) throw cannot_start(argv[0], err);
  return pid;
}

namespace {
int status_code(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 255;
}
}  // namespace

int wait_exit(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 255;
  return status_code(status);
}

Finished run_to_end(const std::vector<std::string>& argv, const RunOptions& options) {
  int err_pipe[2];
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) throw std::runtime_error("cannot start " + argv.at(0) + ": no pipe");
  pid_t pid = -1;
  try {
    pid = spawn_child(argv, {-1, err_pipe[1], options.inherit_fd, false});
  } catch (...) {
    ::close(err_pipe[0]);
    ::close(err_pipe[1]);
    throw;
  }
  ::close(err_pipe[1]);
  Finished f;
  bool stopped = false;
  char buf[4096];
  auto last_tick = std::chrono::steady_clock::now();
  while (true) {
    pollfd p{err_pipe[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, 100);
    if (ready > 0) {
      const ssize_t n = ::read(err_pipe[0], buf, sizeof buf);
      if (n == 0) break;
      if (n > 0 && f.stderr_text.size() < (1u << 20)) f.stderr_text.append(buf, static_cast<std::size_t>(n));
      if (n < 0 && errno != EINTR) break;
    }
    if (!stopped && options.stop && options.stop()) {
      stopped = true;
      kill(pid, SIGTERM);
    }
    const auto now = std::chrono::steady_clock::now();
    if (options.tick && now - last_tick >= std::chrono::milliseconds(200)) {
      last_tick = now;
      options.tick();
    }
  }
  ::close(err_pipe[0]);
  f.code = wait_exit(pid);
  if (stopped) throw Stopped();
  return f;
}

int poll_exit(pid_t pid) {
  int status = 0;
  const pid_t r = waitpid(pid, &status, WNOHANG);
  if (r == 0) return -1;
  if (r < 0) return 255;
  return status_code(status);
}

}  // namespace swish::io
