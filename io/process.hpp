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

// Starts argv[0] (a full path) with `argv`; its stdout and stderr go to the
// given files ("" keeps ours), its environment is ours plus `env` ("K=V").
// Throws std::runtime_error when it cannot start.
pid_t spawn(const std::vector<std::string>& argv, const std::string& stdout_file = "",
            const std::string& stderr_file = "", const std::vector<std::string>& env = {});

// The descriptors a child started by spawn_child gets: `in` as its stdin and
// `err` as its stderr (-1 keeps ours), `fd3`, when >= 0, as its fd 3; its
// stdout is discarded. `own_group` puts it in a process group of its own with
// no signals blocked (a terminal's Ctrl-C then reaches only swish, which
// decides what becomes of the child's work).
struct ChildIo {
  int in = -1;
  int err = -1;
  int fd3 = -1;
  bool own_group = false;
};

// Starts argv[0] (a full path) with `argv` and the descriptors `io`, in our
// environment. Throws std::runtime_error when it cannot start.
pid_t spawn_child(const std::vector<std::string>& argv, const ChildIo& io);

// Thrown by run_to_end when its `stop` asked the child to end.
class Stopped : public std::runtime_error {
 public:
  Stopped() : std::runtime_error("stopped on request") {}
};

// How run_to_end runs a child: `inherit_fd`, when >= 0, is handed to it as
// its fd 3; `stop` is polled about ten times a second, and once it says true
// the child is ended with SIGTERM and run_to_end throws Stopped; `tick` is
// called about five times a second while the child runs.
struct RunOptions {
  int inherit_fd = -1;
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

// The child's exit status once it has ended: its exit code, or 128 + the
// signal that killed it. wait_exit blocks; poll_exit gives -1 while it runs.
int wait_exit(pid_t pid);
int poll_exit(pid_t pid);

}  // namespace swish::io
