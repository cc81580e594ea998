// Each schema's printer and reader are in step: for every shipped config (config/*.yaml, config/sim/*),
// reading what the printer wrote gives the same configuration field by field, and the printer writes no key
// the reader refuses (the reader rejects unknown keys). Printing it again gives the same text.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "bus/bus_config.hpp"
#include "config/yaml_config.hpp"
#include "controld_config.hpp"
#include "dds/settings.hpp"
#include "evaluate/evaluate_config.hpp"
#include "sim/scene_file.hpp"
#include "support/same_fields.hpp"
#include "support/temp_dir.hpp"

namespace ildvs {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = ILDVS_SOURCE_DIR "/config";

struct TempDir : test::TempDir {
  TempDir() : test::TempDir("ildvs-roundtrip") {}
};

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// The text after the header comment (which names the file it was read from).
std::string body(const std::string& text) {
  std::size_t at = 0;
  while (text.compare(at, 1, "#") == 0)
    at = text.find('\n', at) + 1;
  return text.substr(at);
}

#define NF(x) ILDVS_NUMBER_FIELD(a, b, x)
#define TF(x) ILDVS_TEXT_FIELD(a, b, x)

void expect_same(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const char* what) {
  for (int i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(a[i], b[i]) << what << "[" << i << "]";
}

void expect_same(const Pose& a, const Pose& b, const char* what) {
  expect_same(a.position, b.position, what);
  EXPECT_NEAR(a.orientation.angularDistance(b.orientation), 0.0, 1e-12) << what;
}

void expect_same(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  test::expect_same_numbers({NF(fx), NF(fy), NF(cx), NF(cy), NF(width), NF(height)});
}

void expect_same(const safety::MotionLimits& a, const safety::MotionLimits& b) {
  test::expect_same_numbers({NF(velocity_norm), NF(acceleration), NF(jerk)});
  expect_same(a.velocity_axis, b.velocity_axis, "velocity_axis");
}

void expect_same(const dds::Settings& a, const dds::Settings& b) {
  test::expect_same_numbers({NF(domain_id), NF(qos.features_deadline_ns), NF(qos.features_lease_ns),
                             NF(qos.status_deadline_ns), NF(security.enabled),
                             NF(security.allow_unsecured_network)});
  test::expect_same_texts({TF(cyclone_config), TF(security.dir)});
}

void expect_same(const bus::BusSettings& a, const bus::BusSettings& b) {
  test::expect_same_numbers({NF(transport.kind), NF(transport.udp_local_port), NF(transport.udp_peer_port),
                             NF(transport.receive_buffer_bytes), NF(protocol), NF(can_fd),
                             NF(bitrates.nominal_bps), NF(bitrates.data_bps), NF(max_load), NF(cycle_rate_hz),
                             NF(heartbeat_period_s), NF(feedback_timeout_ns)});
  test::expect_same_numbers({NF(heartbeat_timeout_ns), NF(pose.robot_node), NF(joint.counts_per_rad),
                             NF(joint.chain.dof()), NF(joint.ik.damping), NF(joint.ik.max_iterations),
                             NF(joint.max_tracking_error_m)});
  test::expect_same_texts({TF(transport.interface), TF(joint.chain.name)});
  EXPECT_EQ(a.joint.node_ids, b.joint.node_ids);
  EXPECT_NEAR(a.joint.max_tracking_error_rad, b.joint.max_tracking_error_rad, 1e-15);
}

void expect_same(const controld::ControldConfig& a, const controld::ControldConfig& b) {
  // The law and the scheme.
  test::expect_same_numbers({NF(control.rate_hz), NF(control.scheme.scheme), NF(control.scheme.split),
                             NF(control.scheme.interaction), NF(control.scheme.law.lambda),
                             NF(control.scheme.law.e0_px), NF(control.scheme.law.e1_px),
                             NF(control.scheme.law.primary), NF(control.scheme.depth.kind),
                             NF(control.scheme.depth.value), NF(control.scheme.depth.min_depth_m)});
  // The state machine's watchdogs and the NODE's pull.
  test::expect_same_numbers({NF(control.timing.max_late_ns), NF(control.timing.overrun_count),
                             NF(control.timing.window_ns), NF(control.measured_speed_window_s),
                             NF(control.measured_speed_margin), NF(control.workspace_fault_margin_m)});
  test::expect_same_numbers({NF(control.feature_timeout_s), NF(control.converge_eta_px),
                             NF(control.converge_dwell_s), NF(control.auto_resume), NF(control.hold_decel_s),
                             NF(control.feedback_timeout_s), NF(control.max_tracking_error_m),
                             NF(control.predict_features), NF(control.belief_gain_per_s),
                             NF(control.belief_position_gain_per_s), NF(control.gate.wall_brake_fraction)});
  // Feature screening, the RT thread, the rest.
  test::expect_same_numbers({NF(features.image_width), NF(features.image_height), NF(features.margin_px),
                             NF(features.min_box_px), NF(features.max_age_s), NF(features.max_future_s),
                             NF(rt.priority), NF(rt.cpu), NF(rt.lock_memory), NF(rt.prefault_stack_kib),
                             NF(node.end_fade_s), NF(status_rate_hz), NF(command_rate.per_s),
                             NF(command_rate.burst)});
  test::expect_same_texts({TF(bus.backend), TF(model_file), TF(desired_source), TF(dds_settings_file)});
  expect_same(a.control.scheme.camera, b.control.scheme.camera);
  expect_same(a.control.scheme.ee_T_cam, b.control.scheme.ee_T_cam, "ee_T_cam");
  for (int i = 0; i < 8; ++i)
    EXPECT_DOUBLE_EQ(a.control.desired[i], b.control.desired[i]) << "desired " << i;
  expect_same(a.control.gate.linear, b.control.gate.linear);
  expect_same(a.control.gate.angular, b.control.gate.angular);
  expect_same(a.control.gate.workspace.min, b.control.gate.workspace.min, "workspace.min");
  expect_same(a.control.gate.workspace.max, b.control.gate.workspace.max, "workspace.max");
  if (a.bus.backend == "loopback") {
    expect_same(a.bus.loopback.initial, b.bus.loopback.initial, "loopback.initial");
    test::expect_same_numbers(
        {NF(bus.loopback.time_constant_s), NF(bus.loopback.silent_after_s), NF(bus.loopback.fault_after_s)});
  } else {
    expect_same(a.bus.hardware, b.bus.hardware);
  }
  expect_same(a.dds, b.dds);
}

// load(print(load(file))) against load(file), and print once more against the first print.
void controld_round_trip(const std::string& file) {
  SCOPED_TRACE(file);
  TempDir dir;
  const controld::ControldConfig first = controld::load_config(file);
  const std::string printed = controld::effective_config_yaml(first);
  const controld::ControldConfig second = controld::load_config(write(dir.file("printed.yaml"), printed));
  expect_same(first, second);
  EXPECT_EQ(body(controld::effective_config_yaml(second)), body(printed));
}

// The shipped controld.yaml with `edit` applied (paths made absolute so the copy may live elsewhere).
std::string controld_variant(const TempDir& dir, const std::function<void(YAML::Node&)>& edit) {
  YAML::Node n = YAML::LoadFile((kConfig / "controld.yaml").string());
  n["dds"]["settings"] = (kConfig / "dds.yaml").string();
  edit(n);
  YAML::Emitter out;
  out << n;
  return write(dir.file("variant.yaml"), out.c_str());
}

TEST(ConfigRoundTrip, ShippedControldConfig) {
  controld_round_trip((kConfig / "controld.yaml").string());
}

TEST(ConfigRoundTrip, ControldVariantsOfEveryBusBackendAndDepthMode) {
  TempDir dir;
  const std::vector<std::function<void(YAML::Node&)>> edits = {
      [](YAML::Node& n) {
        n["bus"] = YAML::Load(
            "{backend: udp, udp: {local_port: 47300, peer_port: 47301}, protocol: joint, can_fd: true, "
            "data_bitrate: 5000000, joint: {counts_per_revolution: 4096, max_tracking_error_deg: 2.5}}");
      },
      [](YAML::Node& n) {
        n["bus"] =
            YAML::Load("{backend: socketcan, interface: can3, protocol: pose, feedback_timeout_ms: 35.5}");
      },
      [](YAML::Node& n) {
        n["camera"]["depth"] = YAML::Load("{mode: object_size, value_m: 0.08, min_depth_m: 0.02}");
        n["control"]["sigma_split"] = "full";
        n["control"]["primary_law"] = "classic";
        n["control"]["interaction"] = "corner_points";
        n["rt"]["priority"] = 0;
        n["rt"]["cpu"] = 1;
        n["bus"]["loopback"]["silent_after_s"] = 2.5;
      },
      [](YAML::Node& n) {
        n.remove("rt");
        n.remove("status");
        n.remove("commands");
        n["camera"]["depth"] = YAML::Load("{mode: constant, value_m: 0.17}");
      },
  };
  for (const auto& edit : edits)
    controld_round_trip(controld_variant(dir, edit));
}

TEST(ConfigRoundTrip, ShippedDdsSettings) {
  TempDir dir;
  const dds::Settings first = dds::load_settings((kConfig / "dds.yaml").string());
  const std::string printed = dds::settings_yaml(first, "printed");
  const dds::Settings second = dds::load_settings(write(dir.file("dds.yaml"), printed));
  expect_same(first, second);
  EXPECT_EQ(dds::settings_yaml(second, "printed"), printed);
  EXPECT_EQ(second.security.dir, (kConfig / "security").string());  // relative to the file it was read from
}

TEST(ConfigRoundTrip, ShippedSimWorlds) {
  TempDir dir;
  for (const char* name : {"cup.yaml", "mouse.yaml"}) {
    SCOPED_TRACE(name);
    const sim::SimWorld first = sim::load_sim_world((kConfig / "sim" / name).string());
    const std::string printed = sim::sim_world_yaml(first, "printed");
    const sim::SimWorld second = sim::load_sim_world(write(dir.file(name), printed));
    expect_same(first.camera.intrinsics, second.camera.intrinsics);
    expect_same(first.camera.ee_T_cam, second.camera.ee_T_cam, "ee_T_cam");
    const auto& a = first.scene;
    const auto& b = second.scene;
    test::expect_same_numbers({NF(table.height_m), NF(table.checker_m), NF(table.centre_m.x()),
                               NF(table.size_m.y()), NF(object.shape), NF(object.yaw_rad),
                               NF(object.position_m.x()), NF(object.position_m.y()),
                               NF(object.cup.bottom_diameter_m), NF(object.cup.rim_width_m),
                               NF(object.cup.floor_m), NF(object.cup.handle.has_value()), NF(light.ambient)});
    expect_same(a.object.size_m, b.object.size_m, "size_m");
    expect_same(a.light.towards_light, b.light.towards_light, "towards_light");
    EXPECT_EQ(sim::sim_world_yaml(second, "printed"), printed);
  }
}

TEST(ConfigRoundTrip, ShippedEvaluateConfig) {
  TempDir dir;
  namespace ev = tools::evaluate;
  const ev::EvaluateConfig first = ev::load_evaluate_config((kConfig / "evaluate.yaml").string());
  const std::string printed = ev::effective_config_yaml(first);
  const ev::EvaluateConfig second = ev::load_evaluate_config(write(dir.file("evaluate.yaml"), printed));
  const auto& a = first;
  const auto& b = second;
  test::expect_same_numbers({NF(goal_demo), NF(trials), NF(horizon_s), NF(perturbation.position_m),
                             NF(perturbation.angle_deg), NF(faults.corner_jitter_px),
                             NF(faults.aspect_jitter), NF(faults.dropout_probability),
                             NF(faults.false_positive_probability), NF(perception_latency_s), NF(workers),
                             NF(hil_feedback_timeout_s), NF(object_radius_m)});
  test::expect_same_texts({TF(goal_box), TF(positions), TF(start_rule)});
  expect_same(a.tool_offset_m, b.tool_offset_m, "tool_offset_m");
  EXPECT_EQ(body(ev::effective_config_yaml(second)), body(printed));
}

TEST(ConfigRoundTrip, ShippedBusConfig) {
  TempDir dir;
  const config::Node root = config::Node::load_file((kConfig / "bus.yaml").string());
  const bus::BusSettings first = bus::parse_bus_config(root.child("bus"), 1000.0);
  root.reject_unknown_keys();
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "bus" << YAML::Value << YAML::BeginMap;
  bus::emit_bus_settings(out, first);
  out << YAML::EndMap << YAML::EndMap;
  const config::Node again = config::Node::load_file(write(dir.file("bus.yaml"), out.c_str()));
  expect_same(first, bus::parse_bus_config(again.child("bus"), 1000.0));
  again.reject_unknown_keys();
}

}  // namespace
}  // namespace ildvs
