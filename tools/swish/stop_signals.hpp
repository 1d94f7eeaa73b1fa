#pragma once
// Ctrl-C and kill, caught while a long subcommand runs, so that it can stop
// between whole frames (or whole variants) and say how far it got.

namespace swish::cli {

// Catches SIGINT and SIGTERM from construction and restores the previous
// handlers on destruction. One at a time.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  // The signal caught, or 0.
  int caught() const;
  // "interrupted" (SIGINT) or "terminated".
  const char* what() const;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

}  // namespace swish::cli
