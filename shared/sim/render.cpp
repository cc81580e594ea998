#include "sim/render.hpp"

#include <algorithm>
#include <cmath>

#include "core/frames.hpp"
#include "sim/ray_caster.hpp"

namespace ildvs::sim {
namespace {

cv::Vec3b shade(const Bgr& c, double factor) {
  // v·factor ≥ 0, so adding ½ and truncating rounds like std::lround, without a libm call per channel (it was
  // a fifth of a frame's time).
  const auto channel = [factor](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::min(255.0, v * factor + 0.5));
  };
  return {channel(c.b), channel(c.g), channel(c.r)};
}

double lambert(const Light& light, const Eigen::Vector3d& normal_base) {
  return light.ambient + (1.0 - light.ambient) * std::max(0.0, normal_base.dot(light.towards_light));
}

// Pixel rows and columns where the object can appear: its silhouette box, one pixel wider; the whole image
// when part of the object is behind the camera (the box is then unknown).
cv::Rect object_region(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam) {
  const cv::Rect image(0, 0, camera.width, camera.height);
  const auto box = silhouette_box(scene, camera, base_T_cam);
  if (!box) return image;
  const int u0 = static_cast<int>(std::floor(box->u_min)) - 1;
  const int v0 = static_cast<int>(std::floor(box->v_min)) - 1;
  const int u1 = static_cast<int>(std::ceil(box->u_max)) + 1;
  const int v1 = static_cast<int>(std::ceil(box->v_max)) + 1;
  return cv::Rect(u0, v0, std::max(0, u1 - u0), std::max(0, v1 - v0)) & image;
}

}  // namespace

void render(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam, cv::Mat& image,
            cv::Mat* object_mask) {
  image.create(camera.height, camera.width, CV_8UC3);
  if (object_mask) {
    object_mask->create(camera.height, camera.width, CV_8UC1);
    object_mask->setTo(0);
  }
  const Eigen::Matrix3d base_R_cam = base_T_cam.orientation.toRotationMatrix();
  const Eigen::Vector3d& eye = base_T_cam.position;
  const Pose object_pose = base_T_object(scene);
  const Eigen::Matrix3d base_R_object = object_pose.orientation.toRotationMatrix();
  const Eigen::Matrix3d object_R_cam = base_R_object.transpose() * base_R_cam;
  const Eigen::Vector3d eye_object = transform_point(inverse(object_pose), eye);
  const cv::Rect region = object_region(scene, camera, base_T_cam);
  const ObjectRayCaster object(scene.object);
  const Table& table = scene.table;
  const Eigen::Vector3d table_normal = Eigen::Vector3d::UnitZ();
  const double table_shade = lambert(scene.light, table_normal);

  for (int v = 0; v < camera.height; ++v) {
    auto* row = image.ptr<cv::Vec3b>(v);
    const double y = (v + 0.5 - camera.cy) / camera.fy;
    const bool object_row = v >= region.y && v < region.y + region.height;
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d ray_cam((u + 0.5 - camera.cx) / camera.fx, y, 1.0);
      const Eigen::Vector3d ray = base_R_cam * ray_cam;  // not normalised: t is depth along the optical axis
      double t_table = -1.0;
      cv::Vec3b colour = {scene.background.b, scene.background.g, scene.background.r};
      if (std::abs(ray.z()) > 1e-12) {
        const double t = (table.height_m - eye.z()) / ray.z();
        const Eigen::Vector3d p = eye + t * ray;
        const Eigen::Vector2d local = p.head<2>() - table.centre_m;
        if (t > 0.0 && std::abs(local.x()) <= table.size_m.x() / 2 &&
            std::abs(local.y()) <= table.size_m.y() / 2) {
          t_table = t;
          bool dark = false;
          if (table.checker_m > 0.0) {
            const auto ix = static_cast<long>(std::floor(local.x() / table.checker_m));
            const auto iy = static_cast<long>(std::floor(local.y() / table.checker_m));
            dark = ((ix + iy) & 1) != 0;
          }
          colour = shade(dark ? table.colour_b : table.colour_a, table_shade);
        }
      }
      if (object_row && u >= region.x && u < region.x + region.width) {
        const auto hit = object.intersect(eye_object, object_R_cam * ray_cam);
        if (hit && (t_table < 0.0 || hit->t < t_table)) {
          colour = shade(scene.object.colour, lambert(scene.light, base_R_object * hit->normal));
          if (object_mask) object_mask->at<std::uint8_t>(v, u) = 255;
        }
      }
      row[u] = colour;
    }
  }
}

}  // namespace ildvs::sim
