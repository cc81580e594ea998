#include "fault_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "fileio/csv_text.hpp"

namespace ildvs::tools::fault {
namespace {

std::string reaction(const FaultResult& r) {
  if (std::isnan(r.reaction_ms)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", r.reaction_ms);
  return text;
}

std::string bound(const Fault& f) {
  if (std::isnan(f.bound_ms)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", f.bound_ms);
  return text;
}

std::string motion(const FaultResult& r) {
  if (!r.motion_judged) return "";
  const MotionPeaks& p = r.motion.peaks;
  char text[320];
  std::snprintf(text, sizeof text,
                "commanded v %.3f m/s, w %.3f rad/s, a %.2f m/s^2, alpha %.2f rad/s^2, jerk %.1f m/s^3, %.1f "
                "rad/s^3; measured v %.3f m/s, w %.3f rad/s, a %.2f m/s^2%s",
                p.linear_velocity, p.angular_velocity, p.linear_acceleration, p.angular_acceleration,
                p.linear_jerk, p.angular_jerk, p.measured_linear_velocity, p.measured_angular_velocity,
                p.measured_linear_acceleration, r.motion.within ? "" : " EXCEEDED");
  return text;
}

}  // namespace

const char* verdict(const FaultResult& r) {
  if (!r.error.empty()) return "ERROR";
  if (!r.skipped.empty()) return "skipped";
  return r.pass ? "pass" : "FAIL";
}

namespace {

// What the measured column says: the measurement, or why there is none.
std::string measured(const FaultResult& r) {
  if (!r.error.empty()) return "set-up failed: " + r.error;
  return r.skipped.empty() ? r.measured : "skipped: " + r.skipped;
}

// A cell of a Markdown table: no pipes or line breaks.
std::string cell(std::string s) {
  for (auto& c : s) {
    if (c == '|') c = '/';
    if (c == '\n') c = ' ';
  }
  return s;
}

}  // namespace

std::string report_markdown(const std::vector<FaultRun>& runs, const std::string& header) {
  std::ostringstream o;
  int passed = 0, skipped = 0;
  for (const auto& r : runs) {
    passed += verdict(r.result) == std::string_view("pass");
    skipped += verdict(r.result) == std::string_view("skipped");
  }
  o << "# ildvs fault run\n\n"
    << header << "\n\n"
    << passed << " of " << runs.size() << " faults met their expectation"
    << (skipped > 0 ? ", " + std::to_string(skipped) + " could not be injected on this host (skipped)" : "")
    << ".\n\n"
    << "| fault | injected | expected | measured | reaction [ms] | bound [ms] | motion (peaks) | controller "
       "alive | recovery | result |\n"
    << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    const FaultResult& x = r.result;
    o << "| " << r.fault->name << " | " << cell(std::string(r.fault->injects)) << " | "
      << cell(std::string(r.fault->expected)) << " | " << cell(measured(x).substr(0, 600)) << " | "
      << reaction(x) << " | " << bound(*r.fault) << " | "
      << cell(motion(x) + (x.motion.within ? "" : ": " + x.motion.exceeded)) << " | "
      << (x.alive_after ? "yes" : "NO") << " | " << cell(x.recovery) << " | " << verdict(x) << " |\n";
  }
  return o.str();
}

std::string report_csv(const std::vector<FaultRun>& runs) {
  std::ostringstream o;
  o << "fault,group,injected,expected,measured,reaction_ms,bound_ms,peak_v_m_s,peak_w_rad_s,peak_a_m_s2,"
       "peak_alpha_rad_s2,peak_jerk_m_s3,peak_angular_jerk_rad_s3,measured_v_m_s,measured_w_rad_s,"
       "measured_a_m_s2,motion_within_limits,controller_alive,recovery,result,wall_s\n";
  for (const auto& r : runs) {
    const FaultResult& x = r.result;
    const MotionPeaks& p = x.motion.peaks;
    char numbers[300] = "";
    if (x.motion_judged)
      std::snprintf(numbers, sizeof numbers, "%.5f,%.5f,%.4f,%.4f,%.2f,%.2f,%.5f,%.5f,%.4f,%s",
                    p.linear_velocity, p.angular_velocity, p.linear_acceleration, p.angular_acceleration,
                    p.linear_jerk, p.angular_jerk, p.measured_linear_velocity, p.measured_angular_velocity,
                    p.measured_linear_acceleration, x.motion.within ? "yes" : "no");
    else
      std::snprintf(numbers, sizeof numbers, ",,,,,,,,,");
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.1f", r.wall_s);
    o << r.fault->name << ',' << r.fault->group << ',' << fileio::csv_text(std::string(r.fault->injects))
      << ',' << fileio::csv_text(std::string(r.fault->expected)) << ',' << fileio::csv_text(measured(x))
      << ',' << reaction(x) << ',' << bound(*r.fault) << ',' << numbers << ','
      << (x.alive_after ? "yes" : "no") << ',' << fileio::csv_text(x.recovery) << ',' << verdict(x) << ','
      << wall << '\n';
  }
  return o.str();
}

}  // namespace ildvs::tools::fault
