#include "node_train/perturbed_starts.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/rng.hpp"
#include "core/so3.hpp"

namespace ildvs::node_train {
namespace {

constexpr int kMaxRefusedInARow = 1000;

// Uniform in the unit ball, by rejection from the cube (exact, and the same numbers on every platform).
Eigen::Vector3d in_unit_ball(Rng& rng) {
  for (;;) {
    const Eigen::Vector3d v(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    if (v.squaredNorm() <= 1.0) return v;
  }
}

Box recorded_box_px(const DemoSample& s, double w, double h) {
  const Eigen::Vector4d& b = s.bbox_normalised;
  return {b[0] * w, b[1] * h, b[2] * w, b[3] * h};
}

}  // namespace

PerturbedStarts perturbed_starts(const DemoSet& set, double image_width, double image_height,
                                 const BoxFromPose& box_at, const PerturbationOptions& o) {
  if (o.starts_per_demo < 1) throw std::invalid_argument("need at least one start per demonstration");
  if (!(o.position_radius_m >= 0.0) || !(o.angle_deg >= 0.0) || !std::isfinite(o.position_radius_m) ||
      !(o.angle_deg <= 180.0)) {
    throw std::invalid_argument(
        "perturbation radius and angle must be finite and non-negative (angle <= 180)");
  }
  PerturbedStarts out;
  Rng rng(o.seed);
  const double max_angle_rad = o.angle_deg * std::numbers::pi / 180.0;
  for (std::size_t d = 0; d < set.demos.size(); ++d) {
    const DemoSample& first = set.demos[d].samples.front();
    const Pose demo_pose{first.position_m, first.orientation};
    const std::optional<Box> seen = box_at(demo_pose);
    if (!seen) {
      throw std::invalid_argument("the world model does not see the object from demonstration " +
                                  std::to_string(set.demos[d].id) + "'s first pose");
    }
    const Box recorded = recorded_box_px(first, image_width, image_height);
    int refused_in_a_row = 0;
    for (int i = 0; i < o.starts_per_demo;) {
      const Eigen::Vector3d delta = o.position_radius_m * in_unit_ball(rng);
      const Eigen::Vector3d phi = max_angle_rad * in_unit_ball(rng);
      const Pose pose{demo_pose.position + delta,
                      (demo_pose.orientation * from_rotation_vector(phi)).normalized()};
      const std::optional<Box> moved = box_at(pose);
      Box box;
      if (moved) {
        box = {recorded.u_min + moved->u_min - seen->u_min, recorded.v_min + moved->v_min - seen->v_min,
               recorded.u_max + moved->u_max - seen->u_max, recorded.v_max + moved->v_max - seen->v_max};
      }
      if (!moved || !is_valid(box)) {
        ++out.rejected;
        if (++refused_in_a_row == kMaxRefusedInARow) {
          throw std::runtime_error("demonstration " + std::to_string(set.demos[d].id) + ": " +
                                   std::to_string(kMaxRefusedInARow) +
                                   " perturbed starts in a row see no object; smaller perturbations?");
        }
        continue;
      }
      refused_in_a_row = 0;
      out.starts.push_back(
          {static_cast<int>(d), i, pose, box, 100.0 * delta.norm(), phi.norm() * 180.0 / std::numbers::pi});
      ++i;
    }
  }
  return out;
}

}  // namespace ildvs::node_train
