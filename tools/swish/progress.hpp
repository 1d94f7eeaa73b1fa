#pragma once
// A progress bar on a terminal (stderr), plain progress lines otherwise.

#include <chrono>
#include <string>

namespace swish::cli {

class Progress {
 public:
  // `total` units of work (e.g. simulated seconds), `unit` names them.
  Progress(std::string label, double total, std::string unit);
  // Reports `done` units; redraws at most ten times a second (a line every 5 s off a terminal).
  void update(double done);
  // Ends the bar (clears it on a terminal).
  void finish();
  ~Progress();

 private:
  void draw(double done);
  std::string label_, unit_;
  double total_;
  bool tty_, shown_ = false, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace swish::cli
