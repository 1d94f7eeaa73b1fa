#include "io/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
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
// argv as execve takes it: pointers into a copy that lives as long as this.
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

namespace {

// What a child gets, in the order the child applies it.
struct Launch {
  int in = -1, out = -1, err = -1, fd3 = -1, fd4 = -1;
  bool own_group = false;
  int death_signal = 0;  // sent to the child when the thread that started it ends (0: none)
};

// Starts argv[0] by fork and execve: posix_spawn cannot ask the kernel to
// end the child with its parent (PR_SET_PDEATHSIG), which is what makes a
// kill -9 of swish end its ffmpeg too instead of leaving it encoding to its
// end. Between fork and execve the child makes only async-signal-safe calls.
pid_t launch(const std::vector<std::string>& argv, char* const* envp, const Launch& l) {
  CArgs args(argv);
  int report[2];  // the child's errno if execve fails; closed by a successful one
  if (::pipe2(report, O_CLOEXEC) != 0) throw cannot_start(argv.at(0), errno);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(report[0]);
    ::close(report[1]);
    throw cannot_start(argv[0], err);
  }
  if (pid == 0) {
    auto fail = [&](int err) {
      (void)!::write(report[1], &err, sizeof err);
      ::_exit(127);
    };
    if (l.death_signal != 0) {
      if (::prctl(PR_SET_PDEATHSIG, l.death_signal) != 0) fail(errno);
      if (::getppid() != parent) ::_exit(127);  // the parent died before the request took
    }
    if (l.own_group && ::setpgid(0, 0) != 0) fail(errno);
    if (l.own_group) {
      sigset_t none;
      sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
    }
    // Every source above the targets first, so that no dup2 overwrites a
    // source still to be moved (a pipe's end may be numbered 3 or 4).
    const int targets[5] = {STDIN_FILENO, STDOUT_FILENO, STDERR_FILENO, 3, 4};
    int sources[5] = {l.in, l.out, l.err, l.fd3, l.fd4};
    for (int& fd : sources)
      if (fd >= 0 && (fd = ::fcntl(fd, F_DUPFD_CLOEXEC, 10)) < 0) fail(errno);
    for (int k = 0; k < 5; ++k)
      if (sources[k] >= 0 && ::dup2(sources[k], targets[k]) < 0) fail(errno);
    ::execve(argv[0].c_str(), args.data(), envp);
    fail(errno);
  }
  ::close(report[1]);
  int err = 0;
  ssize_t n = 0;
  while ((n = ::read(report[0], &err, sizeof err)) < 0 && errno == EINTR) {
  }
  ::close(report[0]);
  if (n == static_cast<ssize_t>(sizeof err)) {
    wait_exit(pid);
    throw cannot_start(argv[0], err);
  }
  return pid;
}

// A file opened for a child's descriptor, closed when this goes.
struct OwnFd {
  int fd = -1;
  ~OwnFd() {
    if (fd >= 0) ::close(fd);
  }
};

OwnFd open_for_child(const std::string& path, int flags) {
  OwnFd f{::open(path.c_str(), flags | O_CLOEXEC, 0644)};
  if (f.fd < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  return f;
}

}  // namespace

pid_t spawn(const std::vector<std::string>& argv, const std::string& stdout_file, const std::string& stderr_file,
            const std::vector<std::string>& env) {
  std::vector<char*> envp;
  std::vector<std::string> extra(env);
  for (char** e = environ; *e; ++e) {
    bool replaced = false;
    for (const std::string& x : env) replaced |= std::strncmp(*e, x.c_str(), x.find('=') + 1) == 0;
    if (!replaced) envp.push_back(*e);
  }
  for (std::string& x : extra) envp.push_back(x.data());
  envp.push_back(nullptr);
  const OwnFd out = stdout_file.empty() ? OwnFd{} : open_for_child(stdout_file, O_WRONLY | O_CREAT | O_TRUNC);
  const OwnFd err = stderr_file.empty() ? OwnFd{} : open_for_child(stderr_file, O_WRONLY | O_CREAT | O_TRUNC);
  Launch l;
  l.out = out.fd;
  l.err = err.fd;
  l.death_signal = SIGKILL;
  return launch(argv, envp.data(), l);
}

pid_t spawn_child(const std::vector<std::string>& argv, const ChildIo& io) {
  const OwnFd null = open_for_child("/dev/null", O_WRONLY);
  Launch l;
  l.in = io.in;
  l.out = null.fd;
  l.err = io.err;
  l.fd3 = io.fd3;
  l.fd4 = io.fd4;
  l.own_group = io.own_group;
  l.death_signal = io.outlives_us ? 0 : SIGKILL;
  return launch(argv, environ, l);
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
    ChildIo io;
    io.err = err_pipe[1];
    io.fd3 = options.inherit_fd;
    io.fd4 = options.inherit_fd4;
    pid = spawn_child(argv, io);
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

RemovedOnDeath::RemovedOnDeath(const std::vector<std::string>& paths) {
  // A socket rather than a pipe: the "all is well" is sent with
  // MSG_NOSIGNAL, so that a guard gone already cannot end swish by SIGPIPE.
  int ends[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    throw std::runtime_error(std::string("cannot start the clean-up guard: ") + std::strerror(errno));
  // At end of file (swish gone) the guard waits for swish's children, which
  // the kernel kills with it, to have stopped writing, then removes.
  std::vector<std::string> argv = {
      "/bin/sh", "-c", "read -r word; [ \"$word\" = done ] && exit 0; sleep 0.3; exec rm -rf -- \"$@\"", "swish-guard"};
  argv.insert(argv.end(), paths.begin(), paths.end());
  const OwnFd null = open_for_child("/dev/null", O_WRONLY);
  ChildIo io;
  io.in = ends[1];
  io.err = null.fd;
  io.own_group = true;
  io.outlives_us = true;
  try {
    pid_ = spawn_child(argv, io);
  } catch (...) {
    ::close(ends[0]);
    ::close(ends[1]);
    throw;
  }
  ::close(ends[1]);
  socket_ = ends[0];
}

RemovedOnDeath::~RemovedOnDeath() {
  static const char kDone[] = "done\n";
  (void)!::send(socket_, kDone, sizeof kDone - 1, MSG_NOSIGNAL);
  ::close(socket_);
  wait_exit(pid_);
}

int poll_exit(pid_t pid) {
  int status = 0;
  const pid_t r = waitpid(pid, &status, WNOHANG);
  if (r == 0) return -1;
  if (r < 0) return 255;
  return status_code(status);
}

}  // namespace swish::io
