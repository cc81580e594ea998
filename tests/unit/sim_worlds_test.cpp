// The simulated world files: the cup's schema (round trip, errors naming file, line and key), and the shipped
// worlds (config/sim/*.yaml) against the shipped demonstrations: one camera, one table, the authors'
// intrinsics, and box residuals at the numbers their headers state.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "config/camera_section.hpp"
#include "demo/demo_task.hpp"
#include "sim/scene_file.hpp"
#include "sim/scene_fit.hpp"

namespace ildvs::sim {
namespace {

const std::string kConfig = ILDVS_SOURCE_DIR "/config";

SimWorld cup_world() {
  SimWorld w;
  w.camera.intrinsics = {609.18, 611.49, 315.01, 246.18, 640, 480};
  w.camera.ee_T_cam.position = Eigen::Vector3d(0.07, -0.03, -0.09);
  SceneObject& o = w.scene.object;
  o.shape = ObjectShape::cup;
  o.size_m = Eigen::Vector3d(0.09, 0.09, 0.095);
  o.position_m = Eigen::Vector2d(0.47, -0.01);
  o.yaw_rad = -2.5;
  o.cup.bottom_diameter_m = 0.065;
  o.cup.rim_width_m = 0.004;
  o.cup.floor_m = 0.008;
  o.cup.handle = CupHandle{0.02, 0.075, 0.025, 0.012};
  w.scene.table.height_m = -0.02;
  return w;
}

SimWorld parse(const std::string& text) {
  return read_sim_world(config::Node::parse(text, "world.yaml"));
}

TEST(SimWorldFile, CupRoundTripsWithItsOpening) {
  const SimWorld w = cup_world();
  const std::string text = sim_world_yaml(w, "a cup");
  const SimWorld r = parse(text);
  const SceneObject& o = r.scene.object;
  ASSERT_EQ(o.shape, ObjectShape::cup);
  EXPECT_EQ(o.size_m, w.scene.object.size_m);
  EXPECT_EQ(o.yaw_rad, -2.5);
  EXPECT_EQ(o.cup.bottom_diameter_m, 0.065);
  EXPECT_EQ(o.cup.rim_width_m, 0.004);
  EXPECT_EQ(o.cup.floor_m, 0.008);
  ASSERT_TRUE(o.cup.handle);
  EXPECT_EQ(o.cup.handle->bottom_m, 0.02);
  EXPECT_EQ(o.cup.handle->top_m, 0.075);
  EXPECT_EQ(o.cup.handle->reach_m, 0.025);
  EXPECT_EQ(o.cup.handle->thickness_m, 0.012);
  // The opening is in the file for readers without geometry: the rim's centre and inner radius.
  const config::Node opening = config::Node::parse(text, "world.yaml").child("object").child("opening");
  const auto centre = opening.numbers("centre_m", 3);
  EXPECT_NEAR(centre[0], 0.47, 1e-9);
  EXPECT_NEAR(centre[1], -0.01, 1e-9);
  EXPECT_NEAR(centre[2], -0.02 + 0.095, 1e-9);
  EXPECT_NEAR(opening.number("radius_m", 0, 1), 0.041, 1e-9);
  // Without a handle, no handle key, and none comes back.
  SimWorld plain = w;
  plain.scene.object.cup.handle.reset();
  const std::string plain_text = sim_world_yaml(plain, "");
  EXPECT_EQ(plain_text.find("handle"), std::string::npos);
  EXPECT_FALSE(parse(plain_text).scene.object.cup.handle);
}

// The line of the first occurrence of `needle` in text (1-based).
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return at == std::string::npos ? -1
                                 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(SimWorldFile, BadCupsAreErrorsNamingFileLineAndKey) {
  const std::string good = sim_world_yaml(cup_world(), "");
  const auto error = [](const std::string& text) -> config::ConfigError {
    try {
      parse(text);
    } catch (const config::ConfigError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return config::ConfigError("", 0, "", "");
  };
  const std::string wide_rim = replaced(good, "rim_width_m: 0.004", "rim_width_m: 0.04");
  config::ConfigError e = error(wide_rim);
  EXPECT_EQ(e.file(), "world.yaml");
  EXPECT_EQ(e.key(), "object.cup.rim_width_m");
  EXPECT_EQ(e.line(), line_of(wide_rim, "rim_width_m"));
  e = error(replaced(good, "radius_m: 0.041", "radius_m: 0.045"));
  EXPECT_EQ(e.key(), "object.opening.radius_m");
  EXPECT_NE(std::string(e.what()).find("derived"), std::string::npos) << e.what();
  e = error(replaced(good, "thickness_m: 0.012", "thickness_m: 0.03"));
  EXPECT_EQ(e.key(), "object.cup.handle.thickness_m");
  e = error(replaced(good, "shape: cup", "shape: box"));
  EXPECT_EQ(e.key(), "object.cup");
  e = error(replaced(good, "  cup:", "  mug:"));
  EXPECT_EQ(e.key(), "object.cup");  // missing for a cup (before the unknown 'mug' is reported)
}

struct Residuals {
  double rms_px = 0.0;
  double max_px = 0.0;
};

Residuals residuals(const SimWorld& world, const std::string& demos_csv) {
  const auto views = demo::view_samples(node_train::load_demo_csv(demos_csv), 640, 480, 5);
  const ObjectSilhouette object(world.scene);
  Residuals r;
  double sq = 0.0;
  for (const auto& v : views) {
    const Eigen::Vector4d e = box_residual(object, world.camera.intrinsics, world.camera.ee_T_cam, v);
    sq += e.squaredNorm();
    r.max_px = std::max(r.max_px, e.cwiseAbs().maxCoeff());
  }
  r.rms_px = std::sqrt(sq / (4.0 * static_cast<double>(views.size())));
  return r;
}

// "Box residuals over 404 views (every 5-th sample): rms 3.60 px, worst 12.3 px." from a world's header.
// (Plain string search: std::regex trips GCC 12's -Wmaybe-uninitialized in the sanitizer build.)
Residuals stated(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# Box residuals over ", 0) != 0) continue;
    const auto rms = line.find(": rms "), worst = line.find(" px, worst ");
    if (rms == std::string::npos || worst == std::string::npos) return {-1.0, -1.0};
    return {std::stod(line.substr(rms + 6)), std::stod(line.substr(worst + 11))};
  }
  return {-1.0, -1.0};
}

TEST(ShippedSimWorlds, OneCameraWithTheAuthorsIntrinsicsAndOneTable) {
  const SimWorld mouse = load_sim_world(kConfig + "/sim/mouse.yaml");
  const SimWorld cup = load_sim_world(kConfig + "/sim/cup.yaml");
  for (const SimWorld* w : {&mouse, &cup}) {
    const auto& k = w->camera.intrinsics;
    EXPECT_EQ(k.fx, 609.18);
    EXPECT_EQ(k.fy, 611.49);
    EXPECT_EQ(k.cx, 315.01);
    EXPECT_EQ(k.cy, 246.18);
    EXPECT_EQ(k.width, 640);
    EXPECT_EQ(k.height, 480);
  }
  EXPECT_EQ(mouse.camera.ee_T_cam.position, cup.camera.ee_T_cam.position);
  EXPECT_EQ(mouse.camera.ee_T_cam.orientation.coeffs(), cup.camera.ee_T_cam.orientation.coeffs());
  EXPECT_EQ(mouse.scene.table.height_m, cup.scene.table.height_m);
  EXPECT_EQ(mouse.scene.object.shape, ObjectShape::box);
  EXPECT_EQ(cup.scene.object.shape, ObjectShape::cup);
  EXPECT_TRUE(cup.scene.object.cup.handle);
  // The controller's camera is the same camera.
  const config::CameraSection controld =
      config::read_camera_section(config::Node::load_file(kConfig + "/controld.yaml").child("camera"));
  EXPECT_EQ(controld.intrinsics.fx, 609.18);
  EXPECT_EQ(controld.intrinsics.cy, 246.18);
  EXPECT_LT((controld.ee_T_cam.position - mouse.camera.ee_T_cam.position).norm(), 1e-9);
  EXPECT_LT(controld.ee_T_cam.orientation.angularDistance(mouse.camera.ee_T_cam.orientation), 1e-9);
}

// The target is rms ≤ 5 px and worst ≤ 20 px for both tasks. The mouse meets it. The cup does not:
// its recorded boxes are not those of any rigid object (the best convex hull of 80 free points under the
// fitted hand-eye leaves 17 px rms on the box edges inside the image, tools/scripts/sim-box-bound, and at the
// fixed final poses of demonstrations 1 and 3 the box still moves by 70 and 45 px), see docs/sim.md. These
// bounds are the numbers reached (cup rms 17.98, worst 92.4), so a regression of the world files or the fit
// shows here.
TEST(ShippedSimWorlds, FitTheShippedDemonstrationsAtTheNumbersTheirHeadersState) {
  const Residuals mouse =
      residuals(load_sim_world(kConfig + "/sim/mouse.yaml"), ILDVS_SOURCE_DIR "/data/demos/mouse_train.csv");
  const Residuals cup =
      residuals(load_sim_world(kConfig + "/sim/cup.yaml"), ILDVS_SOURCE_DIR "/data/demos/cup_train.csv");
  EXPECT_LE(mouse.rms_px, 5.0);
  EXPECT_LE(mouse.max_px, 20.0);
  EXPECT_LE(cup.rms_px, 18.5);
  EXPECT_LE(cup.max_px, 95.0);
  const Residuals mouse_header = stated(kConfig + "/sim/mouse.yaml");
  const Residuals cup_header = stated(kConfig + "/sim/cup.yaml");
  EXPECT_NEAR(mouse_header.rms_px, mouse.rms_px, 0.006);
  EXPECT_NEAR(mouse_header.max_px, mouse.max_px, 0.06);
  EXPECT_NEAR(cup_header.rms_px, cup.rms_px, 0.006);
  EXPECT_NEAR(cup_header.max_px, cup.max_px, 0.06);
}

}  // namespace
}  // namespace ildvs::sim
