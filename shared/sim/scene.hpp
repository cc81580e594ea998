// A small world for the simulated camera: a table plane and one object standing on it, in the robot base
// frame (z up), seen by a camera mounted on the end effector. Pure geometry, no OpenCV: the object's pose,
// the bounding box of its silhouette from a camera pose, and the ray intersections the renderer
// (sim/render.hpp) samples per pixel.
//
// Pixel convention: pixel i spans [i, i + 1) and its centre is at i + 0.5 in the continuous coordinates of
// core/camera.hpp (u = fx·x/z + cx). A box a detector reports around the pixels whose centres lie inside the
// silhouette then matches the silhouette box to ±0.5 px without bias.
#pragma once

#include <cstdint>
#include <optional>

#include "core/box_features.hpp"
#include "core/camera.hpp"

namespace ildvs::sim {

struct Bgr {
  std::uint8_t b = 0;
  std::uint8_t g = 0;
  std::uint8_t r = 0;
};

enum class ObjectShape : std::uint8_t { box, cylinder };

// A convex object standing on the table. Its frame: origin at the centre of its footprint on the table, z up,
// x along its length (turned by yaw_rad about base z).
struct SceneObject {
  ObjectShape shape = ObjectShape::box;
  // box: extents along the object's x, y, z; cylinder: diameter, diameter (equal), height.
  Eigen::Vector3d size_m = Eigen::Vector3d(0.10, 0.05, 0.04);
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // footprint centre, base x and y
  double yaw_rad = 0.0;
  Bgr colour{40, 40, 200};
};

// The plane z = height_m, a rectangle around centre_m with a checkerboard, so camera motion is visible.
struct Table {
  double height_m = 0.0;
  Eigen::Vector2d centre_m = Eigen::Vector2d(0.5, 0.0);
  Eigen::Vector2d size_m = Eigen::Vector2d(1.2, 1.2);
  double checker_m = 0.05;  // side of a checkerboard square; 0: plain
  Bgr colour_a{150, 160, 170};
  Bgr colour_b{120, 128, 136};
};

// A directional light plus ambient: shade = ambient + (1 − ambient)·max(0, n·towards_light).
struct Light {
  Eigen::Vector3d towards_light = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();  // base frame, unit
  double ambient = 0.45;
};

struct Scene {
  Table table;
  SceneObject object;
  Light light;
  Bgr background{70, 60, 55};  // where a ray hits nothing
};

// The simulated camera: its intrinsics and where it sits on the end effector (hand-eye, ee_T_cam).
struct SimCamera {
  CameraIntrinsics intrinsics;
  Pose ee_T_cam;
};

// base_T_object of the scene's object (footprint centre on the table, yaw about z).
Pose base_T_object(const Scene& scene);

// The bounding box of the object's silhouette in pixels, not clipped to the image; nullopt when part of the
// object is not in front of the camera (depth ≤ min_depth_m). A convex object's silhouette is the convex hull
// of its projected points, so the box is the box of its projected vertices (a cylinder's rims are sampled at
// 128 points each: 3·10⁻⁴ of the radius, a few hundredths of a pixel at working distances).
std::optional<Box> silhouette_box(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam,
                                  double min_depth_m = 1e-3);

// What a detector can report of a box: its part inside the image; nullopt when none is.
std::optional<Box> clip_to_image(const Box& box, const CameraIntrinsics& camera);

// The box of the part of the silhouette inside the image: what a perfect detector reports. It differs from
// clip_to_image(silhouette_box) when the silhouette crosses the image border (a clipped polygon's box is
// narrower than the clipped box of the polygon). nullopt when part of the object is behind the camera or none
// of it is in the image.
std::optional<Box> visible_box(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam,
                               double min_depth_m = 1e-3);

// A ray's first hit: parameter t > 0 along origin + t·direction and the outward surface normal, both in the
// frame the ray was given in.
struct RayHit {
  double t = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

// Ray against the object in its own frame (see SceneObject). A ray starting inside the object hits nothing.
std::optional<RayHit> intersect_object_local(const SceneObject& object, const Eigen::Vector3d& origin,
                                             const Eigen::Vector3d& direction);

}  // namespace ildvs::sim
