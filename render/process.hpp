#pragma once
// Child processes (ffmpeg, swish render for each variant of a comparison):
// started with their output in files, waited for or polled.

#include <sys/types.h>

#include <string>
#include <vector>

namespace swish::render {

// The program `name` on PATH (a full path), or "" if there is none.
std::string find_program(const std::string& name);

// Starts argv[0] (a full path) with `argv`; its stdout and stderr go to the
// given files ("" keeps ours), its environment is ours plus `env` ("K=V").
// Throws std::runtime_error when it cannot start.
pid_t spawn(const std::vector<std::string>& argv, const std::string& stdout_file = "",
            const std::string& stderr_file = "", const std::vector<std::string>& env = {});

// Runs argv[0] (a full path) to its end, its stdout discarded and its stderr
// captured; `inherit_fd`, when >= 0, is handed to the child as its fd 3.
// A stop request (limits.hpp) ends the child with SIGTERM.
struct Finished {
  int code = 0;          // exit code, or 128 + signal
  std::string stderr_text;
};
Finished run_to_end(const std::vector<std::string>& argv, int inherit_fd = -1);

// The child's exit status once it has ended: its exit code, or 128 + the
// signal that killed it. wait_exit blocks; poll_exit gives -1 while it runs.
int wait_exit(pid_t pid);
int poll_exit(pid_t pid);

}  // namespace swish::render
