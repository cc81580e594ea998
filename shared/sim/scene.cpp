#include "sim/scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/frames.hpp"
#include "sim/cup_geometry.hpp"
#include "sim/polygon2d.hpp"

namespace ildvs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRimSamples = 128;

void add_rim(std::vector<Eigen::Vector3d>& out, double radius, double z) {
  for (int i = 0; i < kRimSamples; ++i) {
    const double a = 2.0 * kPi * i / kRimSamples;
    out.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
  }
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

// Projects a part's points; false when one is not in front of the camera.
bool project_part(const std::vector<Eigen::Vector3d>& part_base, const CameraIntrinsics& camera,
                  const Eigen::Matrix3d& cam_R_base, const Eigen::Vector3d& cam_p_base, double min_depth,
                  Polygon2d& out) {
  out.clear();
  for (const auto& p : part_base) {
    const Eigen::Vector3d c = cam_R_base * p + cam_p_base;
    if (!(c.z() > min_depth)) return false;
    out.emplace_back(camera.fx * c.x() / c.z() + camera.cx, camera.fy * c.y() / c.z() + camera.cy);
  }
  return true;
}

bool inside_image(const Box& b, const CameraIntrinsics& camera) {
  return b.u_min >= 0.0 && b.v_min >= 0.0 && b.u_max <= camera.width && b.v_max <= camera.height;
}

}  // namespace

Pose base_T_object(const Scene& scene) {
  const SceneObject& o = scene.object;
  return {Eigen::Vector3d(o.position_m.x(), o.position_m.y(), scene.table.height_m),
          Eigen::Quaterniond(Eigen::AngleAxisd(o.yaw_rad, Eigen::Vector3d::UnitZ()))};
}

double cup_outer_radius(const SceneObject& cup, double z) {
  const double bottom = cup.cup.bottom_diameter_m / 2, top = cup.size_m.x() / 2;
  return bottom + (top - bottom) * z / cup.size_m.z();
}

std::optional<CupOpening> cup_opening(const Scene& scene) {
  const SceneObject& o = scene.object;
  if (o.shape != ObjectShape::cup) return std::nullopt;
  return CupOpening{Eigen::Vector3d(o.position_m.x(), o.position_m.y(), scene.table.height_m + o.size_m.z()),
                    o.size_m.x() / 2 - o.cup.rim_width_m, o.cup.rim_width_m};
}

std::optional<ShapeProblem> cup_shape_problem(const SceneObject& o) {
  const CupShape& c = o.cup;
  const double h = o.size_m.z();
  if (!(o.size_m.x() > 0 && o.size_m.x() == o.size_m.y() && h > 0))
    return ShapeProblem{"size_m",
                        "a cup's size is its rim diameter twice (equal) and its height, all positive"};
  if (!(c.bottom_diameter_m > 0)) return ShapeProblem{"bottom_diameter_m", "must be positive"};
  const double narrowest = std::min(o.size_m.x(), c.bottom_diameter_m) / 2;
  if (!(c.rim_width_m > 0 && c.rim_width_m < narrowest))
    return ShapeProblem{"rim_width_m",
                        "must be positive and less than the smaller of the rim's and the bottom's "
                        "radius (" +
                            number(narrowest) + " m)"};
  if (!(c.floor_m >= 0 && c.floor_m < h))
    return ShapeProblem{"floor_m", "must be in [0, height) (height " + number(h) + " m)"};
  if (!c.handle) return std::nullopt;
  const CupHandle& k = *c.handle;
  if (!(k.bottom_m >= 0 && k.bottom_m < k.top_m && k.top_m <= h))
    return ShapeProblem{"handle", "needs 0 <= bottom_m < top_m <= the cup's height (" + number(h) + " m)"};
  if (!(k.reach_m > 0)) return ShapeProblem{"handle.reach_m", "must be positive"};
  const double thickest = max_handle_thickness(o, k);
  if (!(k.thickness_m > 0 && k.thickness_m <= thickest))
    return ShapeProblem{"handle.thickness_m", "must be in (0, " + number(thickest) +
                                                  "] m, so that its inner face stays inside the cup's wall"};
  return std::nullopt;
}

std::vector<std::vector<Eigen::Vector3d>> convex_parts(const SceneObject& o) {
  std::vector<std::vector<Eigen::Vector3d>> parts(1);
  auto& body = parts[0];
  switch (o.shape) {
    case ObjectShape::box: {
      const Eigen::Vector3d half(o.size_m.x() / 2, o.size_m.y() / 2, o.size_m.z());
      for (int i = 0; i < 8; ++i)
        body.emplace_back((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                          (i & 4) ? half.z() : 0.0);
      break;
    }
    case ObjectShape::cylinder:
      add_rim(body, o.size_m.x() / 2, 0.0);
      add_rim(body, o.size_m.x() / 2, o.size_m.z());
      break;
    case ObjectShape::cup:
      add_rim(body, o.cup.bottom_diameter_m / 2, 0.0);
      add_rim(body, o.size_m.x() / 2, o.size_m.z());
      if (o.cup.handle) {
        const HandleSlab slab = handle_slab(o, *o.cup.handle);
        parts.emplace_back(slab.vertices.begin(), slab.vertices.end());
      }
      break;
  }
  return parts;
}

ObjectSilhouette::ObjectSilhouette(const Scene& scene) : parts_base_(convex_parts(scene.object)) {
  const Pose base_T_obj = base_T_object(scene);
  for (auto& part : parts_base_) {
    for (auto& p : part)
      p = transform_point(base_T_obj, p);
  }
}

std::optional<Box> ObjectSilhouette::parts_box(const CameraIntrinsics& camera, const Pose& base_T_cam,
                                               double min_depth_m, bool clip_to_image) const {
  const Eigen::Matrix3d cam_R_base = base_T_cam.orientation.toRotationMatrix().transpose();
  const Eigen::Vector3d cam_p_base = -(cam_R_base * base_T_cam.position);
  Polygon2d projected;
  std::optional<Box> out;
  for (const auto& part : parts_base_) {
    if (!project_part(part, camera, cam_R_base, cam_p_base, min_depth_m, projected)) return std::nullopt;
    std::optional<Box> seen = bounds(projected);
    // A part inside the image is seen whole; only one crossing the border needs its hull clipped.
    if (clip_to_image && !inside_image(*seen, camera))
      seen = bounds(clip_to_rectangle(convex_hull(std::move(projected)), camera.width, camera.height));
    if (seen) out = out ? box_union(*out, *seen) : *seen;
  }
  return out;
}

std::optional<Box> ObjectSilhouette::box(const CameraIntrinsics& camera, const Pose& base_T_cam,
                                         double min_depth_m) const {
  return parts_box(camera, base_T_cam, min_depth_m, false);
}

std::optional<Box> ObjectSilhouette::visible_box(const CameraIntrinsics& camera, const Pose& base_T_cam,
                                                 double min_depth_m) const {
  const std::optional<Box> out = parts_box(camera, base_T_cam, min_depth_m, true);
  if (!out || !(out->width() > 0.0 && out->height() > 0.0)) return std::nullopt;
  return out;
}

std::optional<Box> silhouette_box(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam,
                                  double min_depth_m) {
  return ObjectSilhouette(scene).box(camera, base_T_cam, min_depth_m);
}

std::optional<Box> visible_box(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam,
                               double min_depth_m) {
  return ObjectSilhouette(scene).visible_box(camera, base_T_cam, min_depth_m);
}

std::optional<Box> clip_to_image(const Box& b, const CameraIntrinsics& camera) {
  const Box c{std::clamp(b.u_min, 0.0, double(camera.width)), std::clamp(b.v_min, 0.0, double(camera.height)),
              std::clamp(b.u_max, 0.0, double(camera.width)),
              std::clamp(b.v_max, 0.0, double(camera.height))};
  if (!(c.width() > 0.0 && c.height() > 0.0)) return std::nullopt;
  return c;
}

}  // namespace ildvs::sim
