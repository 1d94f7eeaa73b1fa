#pragma once
// Child processes (ffmpeg, swish render for each variant of a comparison):
// started with their output in files, waited for or polled.

#include <sys/types.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swish::io {

// The program `name` on PATH (a full path), or "" if there is none.
std::string find_program(const std::string& name);

// Every child ends with swish: the kernel kills it (SIGKILL) when the thread
// that started it ends, kill -9 of swish included, so children are started
// from the main thread. (Children write into unnamed files or folders that
// a RemovedOnDeath guards: a killed child leaves nothing.)

// Starts argv[0] (a full path) with `argv`; its stdout and stderr go to the
// given files ("" keeps ours), its environment is ours plus `env` ("K=V").
// Throws std::runtime_error when it cannot start.
pid_t spawn(const std::vector<std::string>& argv, const std::string& stdout_file = "",
            const std::string& stderr_file = "", const std::vector<std::string>& env = {});

// The descriptors a child started by spawn_child gets: `in` as its stdin and
// `err` as its stderr (-1 keeps ours), `fd3` and `fd4`, when >= 0, as its
// fds 3 and 4; its stdout is discarded. `own_group` puts it in a process
// group of its own with no signals blocked (a terminal's Ctrl-C then reaches
// only swish, which decides what becomes of the child's work).
// `outlives_us`: the one child that must not end with swish (RemovedOnDeath's
// guard).
struct ChildIo {
  int in = -1;
  int err = -1;
  int fd3 = -1;
  int fd4 = -1;
  bool own_group = false;
  bool outlives_us = false;
};

// Starts argv[0] (a full path) with `argv` and the descriptors `io`, in our
// environment. Throws std::runtime_error when it cannot start.
pid_t spawn_child(const std::vector<std::string>& argv, const ChildIo& io);

// Thrown by run_to_end when its `stop` asked the child to end.
class Stopped : public std::runtime_error {
 public:
  Stopped() : std::runtime_error("stopped on request") {}
};

// How run_to_end runs a child: `inherit_fd` and `inherit_fd4`, when >= 0,
// are handed to it as its fds 3 and 4; `stop` is polled about ten times a
// second, and once it says true the child is ended with SIGTERM and
// run_to_end throws Stopped; `tick` is called about five times a second
// while the child runs.
struct RunOptions {
  int inherit_fd = -1;
  int inherit_fd4 = -1;
  std::function<bool()> stop;
  std::function<void()> tick;
};

// Runs argv[0] (a full path) to its end, its stdout discarded and its stderr
// captured (the first MiB).
struct Finished {
  int code = 0;  // exit code, or 128 + signal
  std::string stderr_text;
};
Finished run_to_end(const std::vector<std::string>& argv, const RunOptions& options = {});

// Paths that are removed should swish die before this is destroyed, kill -9
// included: a guard process (sh, in a process group of its own) reads one
// end of a socket pair whose other end only swish holds; at its end of file it
// waits for swish's children to have gone and removes the paths. Destroying
// this tells the guard all went well: the owner removes or keeps the paths
// itself. For what a run must make under a name while it works (compare's
// frames folder and its working folder).
class RemovedOnDeath {
 public:
  explicit RemovedOnDeath(const std::vector<std::string>& paths);
  ~RemovedOnDeath();
  RemovedOnDeath(const RemovedOnDeath&) = delete;
  RemovedOnDeath& operator=(const RemovedOnDeath&) = delete;

 private:
  int socket_ = -1;
  pid_t pid_ = -1;
};

// The child's exit status once it has ended: its exit code, or 128 + the
// signal that killed it. wait_exit blocks; poll_exit gives -1 while it runs.
int wait_exit(pid_t pid);
int poll_exit(pid_t pid);

}  // namespace swish::io
