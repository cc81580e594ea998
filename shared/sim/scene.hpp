// A small world for the simulated camera: a table plane and one object standing on it, in the robot base
// frame (z up), seen by a camera mounted on the end effector. Pure geometry, no OpenCV: the object's pose and
// parts, the bounding box of its silhouette from a camera pose, and the ray intersections the renderer
// (sim/render.hpp) samples per pixel.
//
// Pixel convention: pixel i spans [i, i + 1) and its centre is at i + 0.5 in the continuous coordinates of
// core/camera.hpp (u = fx·x/z + cx). A box a detector reports around the pixels whose centres lie inside the
// silhouette then matches the silhouette box to ±0.5 px without bias.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/box_features.hpp"
#include "core/camera.hpp"

namespace ildvs::sim {

struct Bgr {
  std::uint8_t b = 0;
  std::uint8_t g = 0;
  std::uint8_t r = 0;
};

enum class ObjectShape : std::uint8_t { box, cylinder, cup };

// A cup's handle: a slab on the body's side at the object's +x, so the object's yaw is the handle's direction
// about the cup's axis. A real handle is a ring, but a box only sees its convex hull, which the slab is: its
// inner face lies in the body's wall (half the rim width inside the outer surface, parallel to it), its outer
// face is vertical, its sides are parallel to the x-z plane.
struct CupHandle {
  double bottom_m = 0.02;  // its extent along the cup's axis, above the table
  double top_m = 0.075;
  double reach_m = 0.025;      // its outer face's distance from the body's widest radius over that extent
  double thickness_m = 0.012;  // its extent across (object y); at most √(4·r·w − w²) for body radius r and
                               // rim width w, so that the inner face stays inside the wall
};

// A cup: a truncated cone (size_m: outer diameter at the rim, the same again, height; the bottom diameter
// here), open at the top. The wall has the rim's width all the way down (the inner surface is the outer one
// moved inwards by rim_width_m), the inside has a floor at floor_m above the table, so from above the inside
// is seen; the whole cup has one colour, so a colour detector sees one blob.
struct CupShape {
  double bottom_diameter_m = 0.065;  // outer, at the table
  double rim_width_m = 0.004;        // wall thickness: the opening's radius is size_m.x()/2 − rim_width_m
  double floor_m = 0.008;            // the inside's floor above the table (< the cup's height)
  std::optional<CupHandle> handle;
};

// An object standing on the table. Its frame: origin at the centre of its footprint on the table, z up, x
// along its length (a box), towards its handle (a cup), turned by yaw_rad about base z.
struct SceneObject {
  ObjectShape shape = ObjectShape::box;
  // box: extents along the object's x, y, z; cylinder: diameter, diameter (equal), height; cup: outer
  // diameter at the rim, the same, height (the bounding cylinder of its body).
  Eigen::Vector3d size_m = Eigen::Vector3d(0.10, 0.05, 0.04);
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // footprint centre, base x and y
  double yaw_rad = 0.0;
  Bgr colour{40, 40, 200};
  CupShape cup;  // the rest of a cup's shape (shape == cup only)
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

// A cup's outer radius at height z above the table (linear from the bottom's to the rim's).
double cup_outer_radius(const SceneObject& cup, double z);

// Where a dropped object must go: the circle inside a cup's rim, in the base frame. nullopt for other shapes.
struct CupOpening {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // on the cup's axis, at the rim's height
  double radius_m = 0.0;                               // inner radius at the rim
  double rim_width_m = 0.0;                            // the rim around it
};
std::optional<CupOpening> cup_opening(const Scene& scene);

// What is wrong with a cup's dimensions (the key under the object's `cup:` map, or "size_m", and why), or
// nullopt when they describe a cup: positive sizes, an opening and a floor inside the body, a handle on its
// side whose inner face stays inside the wall.
struct ShapeProblem {
  std::string key;
  std::string problem;
};
std::optional<ShapeProblem> cup_shape_problem(const SceneObject& cup);

// The object as convex parts in its own frame, each as points whose convex hull it is: a box's 8 vertices; a
// cylinder's or a cup body's two rims, sampled at 128 points each (the polygon misses a rim's extreme by at
// most r·(1 − cos(π/128)) = 3·10⁻⁴·r, a few hundredths of a pixel at working distances); a handle's 8
// vertices. The silhouette is the union of the parts' projected hulls (a cup's opening lies inside its rim).
std::vector<std::vector<Eigen::Vector3d>> convex_parts(const SceneObject& object);

// The object's parts placed in the base frame once, for many views of one scene (the fit evaluates hundreds).
class ObjectSilhouette {
 public:
  explicit ObjectSilhouette(const Scene& scene);

  // See silhouette_box and visible_box below.
  std::optional<Box> box(const CameraIntrinsics& camera, const Pose& base_T_cam, double min_depth_m) const;
  std::optional<Box> visible_box(const CameraIntrinsics& camera, const Pose& base_T_cam,
                                 double min_depth_m) const;

 private:
  // The union of the parts' boxes; with clip_to_image, each part crossing the border clipped to the image.
  std::optional<Box> parts_box(const CameraIntrinsics& camera, const Pose& base_T_cam, double min_depth_m,
                               bool clip_to_image) const;

  std::vector<std::vector<Eigen::Vector3d>> parts_base_;
};

// The bounding box of the object's silhouette in pixels, not clipped to the image; nullopt when part of the
// object is not in front of the camera (depth ≤ min_depth_m). It is the union of the boxes of the convex
// parts' projected points.
std::optional<Box> silhouette_box(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam,
                                  double min_depth_m = 1e-3);

// What a detector can report of a box: its part inside the image; nullopt when none is.
std::optional<Box> clip_to_image(const Box& box, const CameraIntrinsics& camera);

// The box of the part of the silhouette inside the image: what a perfect detector reports, the union over
// the convex parts of the box of each part's projected hull clipped to the image. It differs from
// clip_to_image(silhouette_box) when the silhouette crosses the image border (a clipped polygon's box is
// narrower than the clipped box of the polygon). nullopt when part of the object is behind the camera or none
// of it is in the image.
std::optional<Box> visible_box(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam,
                               double min_depth_m = 1e-3);

// A ray's first hit: parameter t > 0 along origin + t·direction and the outward surface normal (of the
// surface the ray meets, so inside a cup it points away from the wall), both in the frame the ray was given
// in.
struct RayHit {
  double t = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

// Ray against the object in its own frame (see SceneObject). A ray starting inside the object (for a cup:
// inside its body's outer surface, its opening included) hits nothing.
std::optional<RayHit> intersect_object_local(const SceneObject& object, const Eigen::Vector3d& origin,
                                             const Eigen::Vector3d& direction);

}  // namespace ildvs::sim
