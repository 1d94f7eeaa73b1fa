#include "tools/swish/stop_signals.hpp"

#include <csignal>

#include "engine/limits.hpp"

namespace swish::cli {

namespace {
extern "C" void on_stop_signal(int sig) {
  if (swish::stop_requested()) {
    // Asked twice: whatever is running did not stop in time; end now.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  swish::request_stop(sig);
}
}  // namespace

StopSignals::StopSignals() {
  swish::clear_stop_request();
  old_int_ = std::signal(SIGINT, on_stop_signal);
  old_term_ = std::signal(SIGTERM, on_stop_signal);
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
}

int caught_signal() { return swish::stop_requested(); }

const char* caught_what() { return swish::stop_requested() == SIGINT ? "interrupted" : "terminated"; }

}  // namespace swish::cli
