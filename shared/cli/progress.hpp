// Progress reporting for long work: a redrawn bar with rate and ETA on a terminal, plain periodic lines
// otherwise (logs, CI), so a pipe never fills with carriage returns.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace ildvs::cli {

class ProgressBar {
 public:
  // total: the number of units of work. stream: where to draw (stderr by default, so stdout stays data).
  ProgressBar(std::string label, std::uint64_t total, std::FILE* stream = stderr);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Reports `done` units finished; `detail` (e.g. "loss 0.123") is shown beside the bar. Cheap to call often:
  // it redraws at most 10 times a second on a terminal and every 10 % (or 30 s) otherwise.
  void update(std::uint64_t done, std::string_view detail = {});
  // Draws the final state and ends the line.
  void finish(std::string_view detail = {});

  bool interactive() const { return interactive_; }

 private:
  void draw(std::uint64_t done, std::string_view detail, bool final);

  std::string label_;
  std::uint64_t total_;
  std::FILE* stream_;
  bool interactive_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::uint64_t last_decile_ = 0;
};

// "1h02m", "3m07s", "12.3s".
std::string format_duration(double seconds);

}  // namespace ildvs::cli
