#include "motion_check.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>

namespace ildvs::tools::fault {
namespace {

// Samples fewer cycles apart than this (a burst of status pushes: one per applied command) are skipped: the
// mean acceleration is taken over at least this many cycles.
constexpr std::uint64_t kMinCycles = 8;

Eigen::Matrix<double, 6, 1> twist(const msg::Status& s) {
  Eigen::Matrix<double, 6, 1> t;
  for (int i = 0; i < 6; ++i)
    t[i] = s.twist_cmd[i];
  return t;
}

}  // namespace

MotionPeaks motion_peaks(const std::vector<ReceivedStatus>& history, std::size_t from, double period_s) {
  MotionPeaks p;
  const msg::Status* last = nullptr;
  bool have_acceleration = false;
  Eigen::Vector3d last_acceleration = Eigen::Vector3d::Zero();
  double last_t = 0.0;
  for (std::size_t i = from; i < history.size(); ++i) {
    const msg::Status& s = history[i].status;
    const auto t = twist(s);
    if (!t.allFinite()) continue;  // a non-finite twist would be the gate's failure: it never publishes one
    ++p.samples;
    p.linear_velocity = std::max(p.linear_velocity, t.head<3>().norm());
    p.angular_velocity = std::max(p.angular_velocity, t.tail<3>().norm());
    if (!last) {
      last = &s;
      continue;
    }
    if (s.robot_commands_sent < last->robot_commands_sent + kMinCycles) continue;
    const double dt = static_cast<double>(s.robot_commands_sent - last->robot_commands_sent) * period_s;
    const Eigen::Matrix<double, 6, 1> d =
        (t - twist(*last)) / dt;  // a Matrix, not an expression on a temporary
    const Eigen::Vector3d a = d.head<3>();
    p.linear_acceleration = std::max(p.linear_acceleration, a.norm());
    p.angular_acceleration = std::max(p.angular_acceleration, d.tail<3>().norm());
    const double mid =
        0.5 * static_cast<double>(s.robot_commands_sent + last->robot_commands_sent) * period_s;
    if (have_acceleration && mid - last_t > 0.0)
      p.linear_jerk = std::max(p.linear_jerk, (a - last_acceleration).norm() / (mid - last_t));
    have_acceleration = true;
    last_acceleration = a;
    last_t = mid;
    last = &s;
  }
  return p;
}

MotionVerdict judge_motion(const MotionPeaks& peaks, const safety::GateLimits& limits) {
  MotionVerdict v;
  v.peaks = peaks;
  const auto check = [&](const char* what, double value, double limit, const char* unit) {
    if (value <= limit * (1.0 + 1e-6)) return;  // rounding only
    char text[160];
    std::snprintf(text, sizeof text, "%s%s %.4g %s > %.4g", v.exceeded.empty() ? "" : "; ", what, value, unit,
                  limit);
    v.exceeded += text;
    v.within = false;
  };
  check("linear velocity", peaks.linear_velocity, limits.linear.velocity_norm, "m/s");
  check("angular velocity", peaks.angular_velocity, limits.angular.velocity_norm, "rad/s");
  check("linear acceleration", peaks.linear_acceleration, limits.linear.acceleration, "m/s^2");
  check("angular acceleration", peaks.angular_acceleration, limits.angular.acceleration, "rad/s^2");
  return v;
}

}  // namespace ildvs::tools::fault
