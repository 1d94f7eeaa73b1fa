#include "tools/swish/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace swish::cli {

Progress::Progress(std::string label, double total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(double done) {
  const auto now = std::chrono::steady_clock::now();
  const auto every = tty_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5000);
  if (now - last_ < every) return;
  last_ = now;
  draw(done);
}

void Progress::draw(double done) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = total_ > 0 ? std::min(1.0, done / total_) : 1.0;
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
  // Whole units (frames) print whole; fractional ones (seconds) with two decimals.
  const int decimals = total_ == std::floor(total_) ? 0 : 2;
  if (tty_) {
    const int width = 30, fill = static_cast<int>(frac * width);
    std::string bar(static_cast<std::size_t>(fill), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%s [%s] %5.1f%%  %.*f/%.*f %s  %.2f %s/s  ETA %.0f s ", label_.c_str(), bar.c_str(),
                 100 * frac, decimals, done, decimals, total_, unit_.c_str(), rate, unit_.c_str(), eta);
  } else {
    std::fprintf(stderr, "%s: %.1f%% (%.*f/%.*f %s, %.2f %s/s, ETA %.0f s)\n", label_.c_str(), 100 * frac, decimals,
                 done, decimals, total_, unit_.c_str(), rate, unit_.c_str(), eta);
  }
  std::fflush(stderr);
  shown_ = true;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (tty_ && shown_) std::fprintf(stderr, "\r\033[K");
}

Progress::~Progress() { finish(); }

}  // namespace swish::cli
