// The simulated world files: the cup's schema (round trip, errors naming file, line and key).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/scene_file.hpp"

namespace ildvs::sim {
namespace {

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

}  // namespace
}  // namespace ildvs::sim
