#include "sim/scene_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/frames.hpp"
#include "core/so3.hpp"
#include "sim/least_squares.hpp"

namespace ildvs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPenaltyPx = 1000.0;

// Parameter vector: hand-eye rotation vector (a correction of the start rotation), hand-eye offset (m),
// object x, y (m), then box: yaw (rad), length, width (m); cylinder: diameter (m).
struct Layout {
  ObjectShape shape;
  Eigen::Index size() const { return shape == ObjectShape::box ? 11 : 9; }
};

struct Decoded {
  Pose ee_T_cam;
  SceneObject object;
};

Decoded decode(const Eigen::VectorXd& x, const Eigen::Quaterniond& start_rotation, const SceneFitOptions& o) {
  Decoded d;
  d.ee_T_cam.orientation = (start_rotation * from_rotation_vector(x.segment<3>(0))).normalized();
  d.ee_T_cam.position = x.segment<3>(3);
  d.object.shape = o.shape;
  d.object.position_m = x.segment<2>(6);
  if (o.shape == ObjectShape::box) {
    d.object.yaw_rad = x[8];
    d.object.size_m = Eigen::Vector3d(std::abs(x[9]), std::abs(x[10]), o.object_height_m);
  } else {
    d.object.size_m = Eigen::Vector3d(std::abs(x[8]), std::abs(x[8]), o.object_height_m);
  }
  return d;
}

Scene scene_of(const SceneObject& object, double table_height) {
  Scene s;
  s.object = object;
  s.table.height_m = table_height;
  return s;
}

}  // namespace

Eigen::Vector4d box_residual(const Scene& scene, const CameraIntrinsics& camera, const Pose& ee_T_cam,
                             const ViewSample& sample) {
  const auto seen = visible_box(scene, camera, compose(sample.base_T_ee, ee_T_cam));
  if (!seen) return Eigen::Vector4d::Constant(kPenaltyPx);
  return {seen->u_min - sample.box_px.u_min, seen->v_min - sample.box_px.v_min,
          seen->u_max - sample.box_px.u_max, seen->v_max - sample.box_px.v_max};
}

Eigen::Vector3d nearest_point_to_box_rays(const std::vector<ViewSample>& samples,
                                          const CameraIntrinsics& camera, const Pose& ee_T_cam) {
  // Σ (I − d dᵀ)(p − c) = 0 over rays c + t·d.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& s : samples) {
    const Pose base_T_cam = compose(s.base_T_ee, ee_T_cam);
    const Eigen::Vector2d centre((s.box_px.u_min + s.box_px.u_max) / 2,
                                 (s.box_px.v_min + s.box_px.v_max) / 2);
    const Eigen::Vector2d n = pixel_to_normalised(camera, centre);
    const Eigen::Vector3d d = (base_T_cam.orientation * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
    const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - d * d.transpose();
    a += m;
    b += m * base_T_cam.position;
  }
  return a.ldlt().solve(b);
}

SceneFitResult fit_scene(const std::vector<ViewSample>& samples, const SceneFitOptions& o) {
  if (samples.empty()) throw std::invalid_argument("fit_scene: no samples");
  if (!is_valid(o.camera)) throw std::invalid_argument("fit_scene: invalid camera intrinsics");
  if (o.yaw_starts < 1) throw std::invalid_argument("fit_scene: yaw_starts must be at least 1");
  const Layout layout{o.shape};
  // Every start (8 hand-eye rotations about the flange axis, and for a box two object yaws) runs a few
  // iterations; the best two run to convergence. Bounding boxes are piecewise smooth in the parameters, so
  // starts far from the truth stall in poor local minima and are cheap to drop early.
  struct Start {
    Eigen::Quaterniond rotation;
    Eigen::VectorXd x;
    double cost = 0.0;
  };
  std::vector<Start> starts;
  const auto residuals_for = [&](const Eigen::Quaterniond& start) {
    return [&samples, &o, start](const Eigen::VectorXd& x) {
      const Decoded d = decode(x, start, o);
      const Scene scene = scene_of(d.object, o.table_height_m);
      Eigen::VectorXd r(4 * static_cast<Eigen::Index>(samples.size()));
      for (std::size_t i = 0; i < samples.size(); ++i)
        r.segment<4>(4 * static_cast<Eigen::Index>(i)) =
            box_residual(scene, o.camera, d.ee_T_cam, samples[i]);
      return r;
    };
  };
  Eigen::VectorXd scale = Eigen::VectorXd::Constant(layout.size(), 0.01);  // rad and m
  for (int k = 0; k < o.yaw_starts; ++k) {
    const Eigen::Quaterniond start(Eigen::AngleAxisd(2.0 * kPi * k / o.yaw_starts, Eigen::Vector3d::UnitZ()));
    const Pose guess{Eigen::Vector3d::Zero(), start};
    const Eigen::Vector3d p = nearest_point_to_box_rays(samples, o.camera, guess);
    // A typical object size from the boxes at the ray-fit point's distance.
    double side_m = 0.0;
    for (const auto& s : samples) {
      const double depth = (compose(s.base_T_ee, guess).position - p).norm();
      side_m += std::max(s.box_px.width() / o.camera.fx, s.box_px.height() / o.camera.fy) * depth;
    }
    side_m = std::clamp(side_m / static_cast<double>(samples.size()), 0.01, 1.0);
    for (const double yaw : {0.0, kPi / 2}) {
      if (o.shape == ObjectShape::cylinder && yaw != 0.0) continue;  // a cylinder has no yaw
      Eigen::VectorXd x0 = Eigen::VectorXd::Zero(layout.size());
      x0.segment<2>(6) = p.head<2>();
      if (o.shape == ObjectShape::box) {
        x0[8] = yaw;
        x0[9] = side_m;
        x0[10] = side_m / 2;
      } else {
        x0[8] = side_m;
      }
      LeastSquaresOptions lso;
      lso.max_iterations = 12;
      const LeastSquaresResult fit = levenberg_marquardt(residuals_for(start), x0, scale, lso);
      starts.push_back({start, fit.x, fit.cost});
    }
  }
  std::sort(starts.begin(), starts.end(), [](const Start& a, const Start& b) { return a.cost < b.cost; });
  starts.resize(std::min<std::size_t>(starts.size(), 2));

  SceneFitResult best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const Start& s : starts) {
    LeastSquaresOptions lso;
    lso.max_iterations = o.max_iterations;
    const auto residuals = residuals_for(s.rotation);
    const LeastSquaresResult fit = levenberg_marquardt(residuals, s.x, scale, lso);
    if (fit.cost >= best_cost) continue;
    best_cost = fit.cost;
    const Decoded d = decode(fit.x, s.rotation, o);
    best.object = d.object;
    best.ee_T_cam = d.ee_T_cam;
    best.iterations = fit.iterations;
    const Eigen::VectorXd r = residuals(fit.x);
    best.rms_px = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
    best.max_px = r.cwiseAbs().maxCoeff();
  }
  // One canonical description: yaw in (−π, π], and for a box the length along x is the longer side.
  if (best.object.shape == ObjectShape::box && best.object.size_m.y() > best.object.size_m.x()) {
    std::swap(best.object.size_m.x(), best.object.size_m.y());
    best.object.yaw_rad += kPi / 2;
  }
  best.object.yaw_rad = std::remainder(best.object.yaw_rad, kPi);  // a box turned by π is the same box
  best.ee_T_cam.orientation.normalize();
  return best;
}

}  // namespace ildvs::sim
