#pragma once
// What a run may ask of the machine, checked before any of it is spent: a
// memory budget for the model (and, in the commands, for frames), and the
// work a run could finish. Also the stop request that Ctrl-C and SIGTERM set,
// which the engine's long loops honour.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/model.hpp"
#include "engine/net_builder.hpp"

namespace swish {

// The machine's memory (physical pages), in bytes.
std::uint64_t physical_memory_bytes();

// The memory budget, in bytes: a quarter of the machine's memory unless set.
std::uint64_t memory_budget_bytes();
void set_memory_budget_bytes(std::uint64_t bytes);

// "3.2 GB", "512 MB": a size for messages.
std::string bytes_text(double bytes);

// Memory a net of these counts needs once built and simulated (model, state,
// integrator and collision buffers, the implicit solve's blocks, the view),
// an estimate a little above what the runs measured.
double net_memory_bytes(const NetCounts& c);

// The work of simulating `seconds` of a model, in element-evaluations: steps
// times (knots + springs + cells + balls) times derivative evaluations a step.
// A run past kMaxWork (about a day on one core) is refused.
inline constexpr double kMaxWork = 1e13;
inline constexpr double kWorkPerSecond = 1e8;  // element-evaluations per second, measured on the basket
double run_work(const Model& m, double seconds);
// "5e+09 steps of 470 knots, 2,300 springs, ...": the run, for messages.
std::string describe_run(const Model& m, double seconds);

// Thrown by the engine's loops once a stop was requested.
class StopRequested : public std::runtime_error {
 public:
  StopRequested() : std::runtime_error("stopped on request") {}
};

// Set from a signal handler (lock-free, so async-signal-safe); the engine
// polls it between steps and inside long probes.
void request_stop(int signal_number);
// The signal that asked, or 0.
int stop_requested();
void clear_stop_request();
// Throws StopRequested when a stop was requested.
inline void honour_stop_request() {
  if (stop_requested()) throw StopRequested();
}

}  // namespace swish
