#include "cli/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace ildvs::cli {

std::string format_duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), (static_cast<int>(s) / 60) % 60);
  }
  return buf;
}

ProgressBar::ProgressBar(std::string label, std::uint64_t total, std::FILE* stream)
    : label_(std::move(label)),
      total_(std::max<std::uint64_t>(total, 1)),
      stream_(stream),
      interactive_(isatty(fileno(stream)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  if (!finished_ && interactive_) std::fputc('\n', stream_);
}

void ProgressBar::update(std::uint64_t done, std::string_view detail) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  const std::uint64_t decile = done * 10 / total_;
  const bool due = interactive_ ? since >= 0.1 : (decile > last_decile_ || since >= 30.0);
  if (!due) return;
  last_draw_ = now;
  last_decile_ = decile;
  draw(done, detail, false);
}

void ProgressBar::finish(std::string_view detail) {
  if (finished_) return;
  draw(total_, detail, true);
  finished_ = true;
}

void ProgressBar::draw(std::uint64_t done, std::string_view detail, bool final) {
  done = std::min(done, total_);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = static_cast<double>(done) / static_cast<double>(total_);
  const double eta = done > 0 ? elapsed * (1.0 - fraction) / fraction : NAN;
  const std::string timing = final ? "in " + format_duration(elapsed) : "ETA " + format_duration(eta);
  if (interactive_) {
    constexpr int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stream_, "\r%s [%s] %3d%% %llu/%llu %s %.*s\033[K", label_.c_str(), bar.c_str(),
                 static_cast<int>(fraction * 100), static_cast<unsigned long long>(done),
                 static_cast<unsigned long long>(total_), timing.c_str(), static_cast<int>(detail.size()),
                 detail.data());
    if (final) std::fputc('\n', stream_);
  } else {
    std::fprintf(stream_, "%s: %3d%% %llu/%llu %s %.*s\n", label_.c_str(), static_cast<int>(fraction * 100),
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
                 timing.c_str(), static_cast<int>(detail.size()), detail.data());
  }
  std::fflush(stream_);
}

}  // namespace ildvs::cli
