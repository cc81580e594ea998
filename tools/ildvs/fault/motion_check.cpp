#include "motion_check.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>

#include "core/so3.hpp"

namespace ildvs::tools::fault {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

Vector6 six(const double (&v)[6]) {
  Vector6 t;
  for (int i = 0; i < 6; ++i)
    t[i] = v[i];
  return t;
}

struct MeasuredSample {
  double t = 0.0;  // s, on the feedback's time base
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// The commanded twist, acceleration and jerk, sample by sample.
void commanded(const std::vector<ReceivedStatus>& history, std::size_t from, double period_s,
               MotionPeaks& p) {
  const msg::Status* last = nullptr;
  for (std::size_t i = from; i < history.size(); ++i) {
    const msg::Status& s = history[i].status;
    const Vector6 v = six(s.twist_cmd), a = six(s.accel_cmd);
    if (!v.allFinite() || !a.allFinite()) continue;  // the gate never publishes one; nothing to judge
    ++p.samples;
    p.linear_velocity = std::max(p.linear_velocity, v.head<3>().norm());
    p.angular_velocity = std::max(p.angular_velocity, v.tail<3>().norm());
    p.linear_acceleration = std::max(p.linear_acceleration, a.head<3>().norm());
    p.angular_acceleration = std::max(p.angular_acceleration, a.tail<3>().norm());
    if (last && s.robot_commands_sent > last->robot_commands_sent) {
      const double dt = static_cast<double>(s.robot_commands_sent - last->robot_commands_sent) * period_s;
      const Vector6 j = (a - six(last->accel_cmd)) / dt;
      p.linear_jerk = std::max(p.linear_jerk, j.head<3>().norm());
      p.angular_jerk = std::max(p.angular_jerk, j.tail<3>().norm());
    }
    last = &s;
  }
}

// The measured pose's mean speed over windows of at least kMeasuredWindowCycles, and the change between
// consecutive windows.
void measured(const std::vector<ReceivedStatus>& history, std::size_t from, double period_s, MotionPeaks& p) {
  const double window_s = static_cast<double>(kMeasuredWindowCycles) * period_s;
  bool have_anchor = false, have_velocity = false;
  MeasuredSample anchor;
  Eigen::Vector3d last_v = Eigen::Vector3d::Zero(), last_w = Eigen::Vector3d::Zero();
  double last_mid = 0.0;
  for (std::size_t i = from; i < history.size(); ++i) {
    const msg::Status& s = history[i].status;
    if (s.robot_feedback_age_s < 0.0) continue;  // no feedback yet
    MeasuredSample m;
    m.t = static_cast<double>(s.robot_commands_sent) * period_s - s.robot_feedback_age_s;
    m.position = Eigen::Vector3d(s.pose_measured[0], s.pose_measured[1], s.pose_measured[2]);
    m.orientation =
        Eigen::Quaterniond(s.pose_measured[3], s.pose_measured[4], s.pose_measured[5], s.pose_measured[6]);
    if (!m.position.allFinite() || !m.orientation.coeffs().allFinite() || m.orientation.norm() < 0.5)
      continue;
    m.orientation.normalize();
    if (!have_anchor) {
      anchor = m;
      have_anchor = true;
      continue;
    }
    const double dt = m.t - anchor.t;
    if (dt < window_s - 1e-9) continue;  // (a window of exactly 20 cycles, up to rounding)
    const Eigen::Vector3d v = (m.position - anchor.position) / dt;
    const Eigen::Vector3d w = rotation_vector(align_hemisphere(m.orientation, anchor.orientation) *
                                              anchor.orientation.conjugate()) /
                              dt;
    ++p.measured_windows;
    p.measured_linear_velocity = std::max(p.measured_linear_velocity, v.norm());
    p.measured_angular_velocity = std::max(p.measured_angular_velocity, w.norm());
    const double mid = 0.5 * (m.t + anchor.t);
    if (have_velocity && mid > last_mid) {
      p.measured_linear_acceleration =
          std::max(p.measured_linear_acceleration, (v - last_v).norm() / (mid - last_mid));
      p.measured_angular_acceleration =
          std::max(p.measured_angular_acceleration, (w - last_w).norm() / (mid - last_mid));
    }
    have_velocity = true;
    last_v = v;
    last_w = w;
    last_mid = mid;
    anchor = m;
  }
}

}  // namespace

MotionPeaks motion_peaks(const std::vector<ReceivedStatus>& history, std::size_t from, double period_s) {
  MotionPeaks p;
  commanded(history, from, period_s, p);
  measured(history, from, period_s, p);
  return p;
}

MotionVerdict judge_motion(const MotionPeaks& peaks, const safety::GateLimits& limits) {
  MotionVerdict v;
  v.peaks = peaks;
  const auto check = [&](const char* what, double value, double limit, double margin, const char* unit) {
    const double allowed = limit * (1.0 + margin);
    if (value <= allowed * (1.0 + 1e-6)) return;  // rounding only
    char text[160];
    std::snprintf(text, sizeof text, "%s%s %.4g %s > %.4g", v.exceeded.empty() ? "" : "; ", what, value, unit,
                  allowed);
    v.exceeded += text;
    v.within = false;
  };
  const auto& lin = limits.linear;
  const auto& ang = limits.angular;
  check("commanded linear velocity", peaks.linear_velocity, lin.velocity_norm, 0.0, "m/s");
  check("commanded angular velocity", peaks.angular_velocity, ang.velocity_norm, 0.0, "rad/s");
  check("commanded linear acceleration", peaks.linear_acceleration, lin.acceleration, 0.0, "m/s^2");
  check("commanded angular acceleration", peaks.angular_acceleration, ang.acceleration, 0.0, "rad/s^2");
  check("commanded linear jerk", peaks.linear_jerk, lin.jerk, 0.0, "m/s^3");
  check("commanded angular jerk", peaks.angular_jerk, ang.jerk, 0.0, "rad/s^3");
  check("measured linear velocity", peaks.measured_linear_velocity, lin.velocity_norm,
        kMeasuredVelocityMargin, "m/s");
  check("measured angular velocity", peaks.measured_angular_velocity, ang.velocity_norm,
        kMeasuredVelocityMargin, "rad/s");
  check("measured linear acceleration", peaks.measured_linear_acceleration, lin.acceleration,
        kMeasuredAccelerationMargin, "m/s^2");
  check("measured angular acceleration", peaks.measured_angular_acceleration, ang.acceleration,
        kMeasuredAccelerationMargin, "rad/s^2");
  return v;
}

}  // namespace ildvs::tools::fault
