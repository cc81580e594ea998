// Arrival statistics of a topic for `ildvs topic hz`: rate, period jitter and the gaps that the senders'
// sequence numbers reveal (samples lost or never sent). Pure: arrival times and sequence numbers in, numbers
// out.
#pragma once

#include <cstdint>
#include <deque>
#include <string>

namespace ildvs::dds {

struct RateReport {
  std::uint64_t samples = 0;  // in the window
  double rate_hz = 0.0;       // (samples - 1) / time from first to last arrival in the window
  double mean_period_ms = 0.0;
  double jitter_ms = 0.0;  // standard deviation of the periods
  double min_period_ms = 0.0;
  double max_period_ms = 0.0;
  std::uint64_t total_samples = 0;  // since start
  std::uint64_t gaps = 0;           // since start: times seq jumped forward by more than 1
  std::uint64_t missing = 0;        // since start: sequence numbers skipped by those jumps
  std::uint64_t out_of_order = 0;   // since start: seq not above the previous one (reordering, restart)
};

class RateMonitor {
 public:
  // window: the number of most recent periods the rate and jitter are computed over.
  explicit RateMonitor(std::size_t window = 1000) : window_(window) {}

  void add(std::int64_t arrival_ns, std::uint64_t seq);
  RateReport report() const;

 private:
  std::size_t window_;
  std::deque<std::int64_t> arrivals_;
  bool have_seq_ = false;
  std::uint64_t last_seq_ = 0;
  RateReport totals_;
};

// "rate 30.00 Hz  period 33.33 ms  jitter 0.41 ms  min 32.10 max 34.90 ms  samples 301  gaps 1 (5 missing)"
std::string format_report(const RateReport& r);

}  // namespace ildvs::dds
