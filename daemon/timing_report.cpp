#include "timing_report.hpp"

#include <fstream>
#include <stdexcept>

namespace ildvs::controld {
namespace {

void series(std::ofstream& out, const char* name, const LogHistogram& h, bool last) {
  const auto us = [&](double q) { return static_cast<double>(h.quantile(q)) * 1e-3; };
  out << "  \"" << name << "\": {\"count\": " << h.count() << ", \"p50_us\": " << us(0.5)
      << ", \"p99_us\": " << us(0.99) << ", \"p999_us\": " << us(0.999)
      << ", \"max_us\": " << static_cast<double>(h.max()) * 1e-3 << "}" << (last ? "\n" : ",\n");
}

std::string escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

void write_timing_report(const std::string& path, const ControlLoop& loop, const RtReport& rt) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write timing report '" + path + "'");
  const LoopStats& s = loop.stats();
  out << "{\n";
  out << "  \"rt\": \"" << escaped(rt.text) << "\",\n";
  out << "  \"fifo\": " << (rt.fifo ? "true" : "false") << ",\n";
  out << "  \"overruns\": " << loop.overruns() << ",\n";
  series(out, "wakeup_latency", s.latency.total(), false);
  series(out, "period", s.period.total(), false);
  series(out, "step", s.step.total(), false);
  series(out, "servo_step", s.servo_step.total(), false);
  series(out, "cycle", s.cycle.total(), true);
  out << "}\n";
}

}  // namespace ildvs::controld
