#include "timing_report.hpp"

#include <nlohmann/json.hpp>

#include "fileio/atomic_file.hpp"

namespace ildvs::controld {
namespace {

nlohmann::ordered_json series(const LogHistogram& h) {
  const auto us = [&](double q) { return static_cast<double>(h.quantile(q)) * 1e-3; };
  return {{"count", h.count()},
          {"p50_us", us(0.5)},
          {"p99_us", us(0.99)},
          {"p999_us", us(0.999)},
          {"max_us", static_cast<double>(h.max()) * 1e-3}};
}

}  // namespace

void write_timing_report(const std::string& path, const ControlLoop& loop, const rt::Report& rt) {
  const LoopStats& s = loop.stats();
  // ordered_json: the keys in the order they are written, as a reader expects them.
  const nlohmann::ordered_json report = {{"rt", rt.text},
                                         {"fifo", rt.fifo},
                                         {"overruns", loop.overruns()},
                                         {"wakeup_latency", series(s.latency.total())},
                                         {"period", series(s.period.total())},
                                         {"step", series(s.step.total())},
                                         {"servo_step", series(s.servo_step.total())},
                                         {"cycle", series(s.cycle.total())}};
  // Written whole or not at all: the benchmark reads it right after the daemon exits.
  fileio::write_file_atomically(path, report.dump(2) + "\n");
}

}  // namespace ildvs::controld
