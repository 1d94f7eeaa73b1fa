#include "stop_signals.hpp"

#include <atomic>
#include <csignal>

namespace swish::cli {

namespace {
std::atomic<int> g_caught{0};
extern "C" void on_stop_signal(int sig) { g_caught = sig; }
}  // namespace

StopSignals::StopSignals() {
  g_caught = 0;
  old_int_ = std::signal(SIGINT, on_stop_signal);
  old_term_ = std::signal(SIGTERM, on_stop_signal);
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
}

int StopSignals::caught() const { return g_caught.load(); }

const char* StopSignals::what() const { return g_caught == SIGINT ? "interrupted" : "terminated"; }

}  // namespace swish::cli
