#include "eval/metrics.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "core/frames.hpp"
#include "core/so3.hpp"

namespace ildvs::eval {

double position_error_cm(const Pose& p, const Pose& demo) {
  return 100.0 * (p.position - demo.position).norm();
}

double relative_orientation_error_deg(const Pose& base_T_ee, const Pose& base_T_object, const Pose& demo_ee,
                                      const Pose& demo_object) {
  const Eigen::Quaterniond now = base_T_object.orientation.conjugate() * base_T_ee.orientation;
  const Eigen::Quaterniond demo = demo_object.orientation.conjugate() * demo_ee.orientation;
  return angle_between_deg(now, demo);
}

std::optional<double> time_to_converge_s(std::span<const double> times, std::span<const double> eta,
                                         double threshold_px) {
  if (times.empty() || times.size() != eta.size()) return std::nullopt;
  std::optional<double> since;
  for (std::size_t i = 0; i < eta.size(); ++i) {
    if (std::isfinite(eta[i]) && eta[i] < threshold_px) {
      if (!since) since = times[i];
    } else {
      since.reset();
    }
  }
  return since;
}

double t975(int dof) {
  // Two-sided 95 % quantiles of Student's t for 1..30 degrees of freedom; the normal's 1.96 beyond.
  static constexpr std::array<double, 30> table{12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                                2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                                2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                                2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return 0.0;
  if (dof <= 30) return table[static_cast<std::size_t>(dof - 1)];
  if (dof <= 60) return 2.000 + (2.042 - 2.000) * (60 - dof) / 30.0;
  return 1.96;
}

MeanCi mean_ci95(std::span<const double> values) {
  std::vector<double> v;
  for (const double x : values)
    if (std::isfinite(x)) v.push_back(x);
  MeanCi r;
  r.n = static_cast<int>(v.size());
  if (v.empty()) return r;
  double sum = 0.0;
  for (const double x : v)
    sum += x;
  r.mean = sum / r.n;
  if (r.n < 2) return r;
  double ss = 0.0;
  for (const double x : v)
    ss += (x - r.mean) * (x - r.mean);
  const double sd = std::sqrt(ss / (r.n - 1));
  r.half_width = t975(r.n - 1) * sd / std::sqrt(static_cast<double>(r.n));
  return r;
}

}  // namespace ildvs::eval
