// `ildvs demo`'s run configs: the shipped templates read by the schemas, changed as structs, written by the
// schemas' printers, and accepted by the schemas again with the task's values in place.
#include "runs/demo_configs.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "controld_config.hpp"
#include "core/box_features.hpp"
#include "dds/settings.hpp"
#include "demo/demo_task.hpp"
#include "node_train/demo_csv.hpp"
#include "perception_config.hpp"
#include "runs/demo_configs.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;

const std::string kSource = ILDVS_SOURCE_DIR;

class DemoConfigsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ildvs-demo-configs-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
    in_.out_dir = dir_.string();
    in_.config_dir = kSource + "/config";
    in_.dds_settings = kSource + "/config/dds.yaml";
    in_.domain = 17;
    in_.world_file = kSource + "/config/sim/mouse.yaml";
    in_.world = sim::load_sim_world(in_.world_file);
    const auto& cam = in_.world.camera.intrinsics;
    in_.task = demo::make_demo_task(node_train::load_demo_csv(kSource + "/data/demos/mouse_train.csv"), 0,
                                    cam.width, cam.height);
    in_.class_name = "mouse";
    in_.scheme = "dvs";
    in_.sigma_split = "paper";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
  DemoConfigInputs in_;
};

TEST_F(DemoConfigsTest, TheLoopbackRunsConfigsCarryTheTaskAndPassTheSchemas) {
  in_.depth = "table-plane";
  in_.interaction = "corner_points";
  in_.rt_priority = 0;
  in_.rt_cpu = 1;
  const DemoConfigFiles f = write_demo_configs(in_);

  const dds::Settings dds = dds::load_settings(f.dds);
  EXPECT_EQ(dds.domain_id, 17);
  EXPECT_EQ(dds.cyclone_config, kSource + "/config/cyclonedds-loopback.xml");

  const controld::ControldConfig c = controld::load_config(f.controld);
  const auto& k = c.control.scheme.camera;
  EXPECT_DOUBLE_EQ(k.fx, in_.world.camera.intrinsics.fx);
  EXPECT_EQ(k.width, in_.world.camera.intrinsics.width);
  EXPECT_NEAR((c.control.scheme.ee_T_cam.position - in_.world.camera.ee_T_cam.position).norm(), 0.0, 1e-12);
  EXPECT_EQ(c.control.scheme.depth.kind, DepthPolicy::Kind::table_plane);
  EXPECT_DOUBLE_EQ(c.control.scheme.depth.value,
                   in_.world.scene.table.height_m + 0.5 * in_.world.scene.object.size_m.z());
  EXPECT_EQ(c.control.scheme.scheme, Scheme::dvs);
  EXPECT_EQ(c.control.scheme.interaction, InteractionModel::corner_points);
  const CornerFeatures goal = corner_features(in_.task.desired_box_px);
  for (int i = 0; i < 8; ++i)
    EXPECT_NEAR(c.control.desired[i], goal[i], 1e-9) << i;
  EXPECT_EQ(c.bus.backend, "loopback");
  EXPECT_NEAR((c.bus.loopback.initial.position - in_.task.start.position).norm(), 0.0, 1e-12);
  EXPECT_TRUE(c.control.auto_resume);
  EXPECT_EQ(c.rt.priority, 0);
  EXPECT_EQ(c.rt.cpu, 1);
  EXPECT_EQ(c.model_file, "");
  EXPECT_EQ(c.dds_settings_file, f.dds);
  EXPECT_TRUE(c.control.gate.workspace.contains(in_.task.start.position));
  // What the plots take from the written file.
  EXPECT_DOUBLE_EQ(f.e0_px, c.control.scheme.law.e0_px);
  EXPECT_DOUBLE_EQ(f.lambda_per_s, c.control.scheme.law.lambda);
  EXPECT_DOUBLE_EQ(f.features_timeout_s, c.control.feature_timeout_s);

  const perception::PerceptionConfig p = perception::load_perception_config(f.perception);
  EXPECT_EQ(p.source.kind, perception::SourceConfig::Kind::sim);
  EXPECT_EQ(p.source.sim.scene, in_.world_file);
  EXPECT_EQ(p.target.class_name, "mouse");
  EXPECT_EQ(p.detector.color.class_name, "mouse");
  ASSERT_TRUE(p.output.desired_corners.has_value());
  EXPECT_NEAR((*p.output.desired_corners)[0], goal[0], 1e-9);
  EXPECT_EQ(p.output.annotate, perception::OutputConfig::Annotate::images);
  EXPECT_EQ(p.output.annotate_path, f.frames_dir);
  EXPECT_EQ(p.publish.dds_settings, f.dds);
  EXPECT_FALSE(p.faults.any());
}

TEST_F(DemoConfigsTest, TheSimrobotBusesAndTheirWatchdogsAreWrittenThroughTheBusSchema) {
  in_.bus_backend = "udp";
  in_.udp_local_port = 47310;
  in_.udp_peer_port = 47311;
  in_.bus_feedback_timeout_s = 0.05;
  in_.faults.corner_jitter_px = 1.5;
  in_.faults.dropout_probability = 0.1;
  in_.faults.seed = 4294967296ULL + 5;  // beyond the schema's range: folded into it
  in_.annotate = false;
  const DemoConfigFiles udp = write_demo_configs(in_);
  const controld::ControldConfig c = controld::load_config(udp.controld);
  EXPECT_EQ(c.bus.backend, "udp");
  EXPECT_EQ(c.bus.hardware.transport.kind, bus::TransportKind::udp);
  EXPECT_EQ(c.bus.hardware.transport.udp_local_port, 47310);
  EXPECT_EQ(c.bus.hardware.transport.udp_peer_port, 47311);
  EXPECT_EQ(c.bus.hardware.protocol, bus::Protocol::pose);
  EXPECT_DOUBLE_EQ(c.control.feedback_timeout_s, 0.05);
  EXPECT_EQ(c.bus.hardware.feedback_timeout_ns, 50'000'000);
  EXPECT_EQ(c.bus.hardware.heartbeat_timeout_ns, 300'000'000);
  const perception::PerceptionConfig p = perception::load_perception_config(udp.perception);
  EXPECT_DOUBLE_EQ(p.faults.corner_jitter_px, 1.5);
  EXPECT_DOUBLE_EQ(p.faults.dropout_probability, 0.1);
  EXPECT_EQ(p.faults.seed, (4294967296ULL + 5) % 2147483647ULL);
  EXPECT_EQ(p.output.annotate, perception::OutputConfig::Annotate::none);

  in_.bus_backend = "socketcan";
  in_.can_interface = "vcan7";
  in_.bus_feedback_timeout_s = 0.2;
  const controld::ControldConfig can = controld::load_config(write_demo_configs(in_).controld);
  EXPECT_EQ(can.bus.hardware.transport.kind, bus::TransportKind::socketcan);
  EXPECT_EQ(can.bus.hardware.transport.interface, "vcan7");
  EXPECT_FALSE(can.bus.hardware.can_fd);
  EXPECT_EQ(can.bus.hardware.heartbeat_timeout_ns, 600'000'000);
}

TEST_F(DemoConfigsTest, ABadChoiceIsRefusedNamingIt) {
  in_.scheme = "pid";
  try {
    write_demo_configs(in_);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "scheme 'pid': expected one of dvs, iil, ildvs");
  }
  in_.scheme = "dvs";
  in_.depth = "stereo";
  EXPECT_THROW(write_demo_configs(in_), std::invalid_argument);
}

}  // namespace
}  // namespace ildvs::tools
