#pragma once
// Ctrl-C and kill, caught for the whole run of a subcommand: the handler
// only sets the engine's stop request (limits.hpp), which the simulation
// honours between steps and the commands between frames or variants, so
// that a run stops within a step and says how far it got. A second signal
// ends the process at once.

namespace swish::cli {

// Catches SIGINT and SIGTERM from construction and restores the previous
// handlers on destruction. One at a time (main has it).
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

// The signal caught, or 0.
int caught_signal();
// "interrupted" (SIGINT) or "terminated".
const char* caught_what();

}  // namespace swish::cli
