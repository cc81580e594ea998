// Small value types shared by the whole control-law core. Fixed-size Eigen only: nothing here allocates.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string_view>

#include "names/enum_names.hpp"

namespace ildvs {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// A twist (v_x, v_y, v_z, ω_x, ω_y, ω_z) in m/s and rad/s. The frame it is expressed in is part of every name
// that holds one (twist_camera, velocity_base, ...).
using Twist = Vector6d;

// The 8 VS features: the box corners C1..C4 in pixels, (u1, v1, ..., u4, v4) (docs/design.md §3.1).
using CornerFeatures = Eigen::Matrix<double, 8, 1>;
// The 4 NODE features 100·(u_min/W, v_min/H, u_max/W, v_max/H) (docs/design.md §3.1).
using NodeFeatures = Eigen::Vector4d;
// Interaction matrix of the four corners, pixels per (m/s, rad/s) of camera twist (docs/design.md §3.2).
using InteractionMatrix = Eigen::Matrix<double, 8, 6>;

// A rigid transform a_T_b: the pose of frame b in frame a.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  static Pose identity() { return {}; }
};

// Outcome of a core computation. Anything but `ok` comes with a zero result: no NaN ever leaves the core.
enum class Status : std::uint8_t {
  ok,
  non_finite_input,    // NaN or Inf among the inputs
  invalid_parameters,  // gains, thresholds or intrinsics out of their domain
  bad_depth,           // the depth policy gave Z ≤ minimum (or the box is degenerate)
  non_finite_output,   // numerical breakdown; never expected, still never propagated
};

inline constexpr names::EnumName<Status> status_names[] = {{Status::ok, "ok"},
                                                           {Status::non_finite_input, "non-finite input"},
                                                           {Status::invalid_parameters, "invalid parameters"},
                                                           {Status::bad_depth, "bad depth"},
                                                           {Status::non_finite_output, "non-finite output"}};
static_assert(names::enum_names_complete(status_names, Status::non_finite_output));

constexpr std::string_view to_string(Status s) {
  return names::enum_name(status_names, s);
}

// A failed computation's result: the zero (default) `Result` with status `s`.
template <typename Result>
Result failure(Status s) {
  Result r;
  r.status = s;
  return r;
}

}  // namespace ildvs
