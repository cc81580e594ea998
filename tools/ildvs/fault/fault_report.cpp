#include "fault_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace ildvs::tools::fault {
namespace {

std::string reaction(const FaultResult& r) {
  if (std::isnan(r.reaction_ms)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", r.reaction_ms);
  return text;
}

std::string motion(const FaultResult& r) {
  if (!r.motion_judged) return "";
  const MotionPeaks& p = r.motion.peaks;
  char text[200];
  std::snprintf(text, sizeof text,
                "v %.3f m/s, w %.3f rad/s, a %.2f m/s^2, alpha %.2f rad/s^2, jerk~ %.0f m/s^3%s",
                p.linear_velocity, p.angular_velocity, p.linear_acceleration, p.angular_acceleration,
                p.linear_jerk, r.motion.within ? "" : " EXCEEDED");
  return text;
}

const char* verdict(const FaultResult& r) {
  return !r.error.empty() ? "ERROR" : r.pass ? "pass" : "FAIL";
}

// A cell of a Markdown table: no pipes or line breaks.
std::string cell(std::string s) {
  for (auto& c : s) {
    if (c == '|') c = '/';
    if (c == '\n') c = ' ';
  }
  return s;
}

// A CSV field, quoted.
std::string field(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

}  // namespace

std::string report_markdown(const std::vector<FaultRun>& runs, const std::string& header) {
  std::ostringstream o;
  int passed = 0;
  for (const auto& r : runs)
    passed += r.result.pass && r.result.error.empty();
  o << "# ildvs fault run\n\n"
    << header << "\n\n"
    << passed << " of " << runs.size() << " faults met their expectation.\n\n"
    << "| fault | injected | expected | measured | reaction [ms] | commanded motion (peaks) | controller "
       "alive | "
       "recovery | result |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    const FaultResult& x = r.result;
    o << "| " << r.fault->name << " | " << cell(std::string(r.fault->injects)) << " | "
      << cell(std::string(r.fault->expected)) << " | "
      << cell(x.error.empty() ? x.measured : "set-up failed: " + x.error.substr(0, 300)) << " | "
      << reaction(x) << " | " << cell(motion(x) + (x.motion.within ? "" : ": " + x.motion.exceeded)) << " | "
      << (x.alive_after ? "yes" : "NO") << " | " << cell(x.recovery) << " | " << verdict(x) << " |\n";
  }
  return o.str();
}

std::string report_csv(const std::vector<FaultRun>& runs) {
  std::ostringstream o;
  o << "fault,group,injected,expected,measured,reaction_ms,peak_v_m_s,peak_w_rad_s,peak_a_m_s2,peak_alpha_"
       "rad_s2,"
       "peak_jerk_m_s3,motion_within_limits,controller_alive,recovery,result,wall_s\n";
  for (const auto& r : runs) {
    const FaultResult& x = r.result;
    const MotionPeaks& p = x.motion.peaks;
    char numbers[200] = "";
    if (x.motion_judged)
      std::snprintf(numbers, sizeof numbers, "%.5f,%.5f,%.4f,%.4f,%.1f,%s", p.linear_velocity,
                    p.angular_velocity, p.linear_acceleration, p.angular_acceleration, p.linear_jerk,
                    x.motion.within ? "yes" : "no");
    else
      std::snprintf(numbers, sizeof numbers, ",,,,,");
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.1f", r.wall_s);
    o << r.fault->name << ',' << r.fault->group << ',' << field(std::string(r.fault->injects)) << ','
      << field(std::string(r.fault->expected)) << ','
      << field(x.error.empty() ? x.measured : "set-up failed: " + x.error) << ',' << reaction(x) << ','
      << numbers << ',' << (x.alive_after ? "yes" : "no") << ',' << field(x.recovery) << ',' << verdict(x)
      << ',' << wall << '\n';
  }
  return o.str();
}

}  // namespace ildvs::tools::fault
