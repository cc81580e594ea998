#include "fault_rig.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bus/free_udp_ports.hpp"
#include "core/box_features.hpp"
#include "core/frames.hpp"
#include "node_train/demo_csv.hpp"
#include "runs/live_run.hpp"
#include "sim/box_camera.hpp"

namespace ildvs::tools::fault {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr auto ACCEPTED = ildvs_msgs_msg_Status_Constants_ACK_ACCEPTED;
constexpr auto SERVOING = ildvs_msgs_msg_Status_Constants_STATE_SERVOING;

// The scripted writer's object: a square as wide as the task's object, on its top face.
sim::PointScene scripted_object(const sim::SimWorld& world) {
  const auto& o = world.scene.object;
  sim::PointScene scene = sim::square_target(o.size_m.x());
  const Eigen::Vector3d centre(o.position_m.x(), o.position_m.y(), world.scene.table.height_m + o.size_m.z());
  for (auto& p : scene.points_world)
    p += centre;
  return scene;
}

std::string pose_text(const Pose& pose) {
  std::ostringstream s;
  s.precision(12);
  const auto& p = pose.position;
  const auto& q = pose.orientation;
  s << p.x() << ',' << p.y() << ',' << p.z() << ',' << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z();
  return s.str();
}

}  // namespace

FaultEnv make_fault_env(const std::string& source_dir, const std::string& dds_settings, int domain) {
  FaultEnv env;
  env.source_dir = source_dir;
  env.dds_settings = dds_settings;
  env.domain = domain;
  env.world_file = fs::absolute(source_dir + "/config/sim/mouse.yaml").string();
  env.world = sim::load_sim_world(env.world_file);
  const node_train::DemoSet demos = node_train::load_demo_csv(source_dir + "/data/demos/mouse_train.csv");
  const auto& cam = env.world.camera.intrinsics;
  env.task = demo::make_demo_task(demos, 0, cam.width, cam.height);
  return env;
}

DemoConfigInputs fault_config_inputs(const FaultEnv& env, const std::string& dir, const std::string& scheme) {
  fs::create_directories(dir);
  DemoConfigInputs in = demo_config_inputs(dir, env.source_dir, env.dds_settings, env.domain, env.world_file,
                                           env.world, env.task, "mouse", scheme, "paper");
  in.annotate = false;
  return in;
}

FaultRig::FaultRig(const FaultEnv& env, const RigSpec& spec) : env_(env), spec_(spec) {
  DemoConfigInputs in = fault_config_inputs(env, spec.dir, "dvs");
  // The goal the loop can reach: the object as the features' source sees it from the demonstrated pose.
  const Pose goal_cam = compose(env.task.goal, env.world.camera.ee_T_cam);
  std::optional<Box> goal;
  if (spec.real_perception) {
    goal = demo::rendered_goal_box(env.task, env.world);
  } else if (const auto c =
                 sim::observe_box(scripted_object(env.world), env.world.camera.intrinsics, goal_cam)) {
    goal = box_from_corners(*c);
  }
  if (!goal) throw std::runtime_error("the object is not in view from the demonstration's final pose");
  in.task.desired_box_px = *goal;
  int controller_port = 0, robot_port = 0;
  if (spec.udp_robot) {
    std::tie(controller_port, robot_port) = bus::free_loopback_udp_ports();
    in.bus_backend = "udp";
    in.udp_local_port = controller_port;
    in.udp_peer_port = robot_port;
    in.bus_feedback_timeout_s = spec.feedback_timeout_s;
  } else if (!spec.can_interface.empty()) {
    in.bus_backend = "socketcan";
    in.can_interface = spec.can_interface;
    in.bus_feedback_timeout_s = spec.feedback_timeout_s;
  }
  in.rt_priority = spec.rt_priority;
  in.rt_cpu = spec.controller_cpu;
  files_ = write_demo_configs(in);
  config_ = controld::load_config(files_.controld);
  settings_ = dds::load_settings(files_.dds);
  op_ = std::make_unique<DemoOperator>(settings_, spec.dir + "/status.jsonl");

  const auto fail = [&](const std::string& what, const std::string& process) {
    throw std::runtime_error(what + "\n--- " + process + ":\n" + log_tail(process));
  };
  if ((spec.udp_robot || !spec.can_interface.empty()) && spec.start_robot) {
    // A real arm's controller runs at RT priority; not in a one-CPU guest, where it would starve the rest.
    std::vector<std::string> argv{env.simrobot,
                                  "--config",
                                  files_.controld,
                                  "--initial-pose",
                                  pose_text(env.task.start),
                                  "--priority",
                                  spec.rt_priority == 0 ? "0" : "70"};
    argv.insert(argv.end(), spec.simrobot_flags.begin(), spec.simrobot_flags.end());
    simrobot_ = start_simrobot(argv, spec.dir + "/simrobot.log", 20s);
  }
  controld_ = std::make_unique<SupervisedProcess>(
      "ildvs-controld", std::vector<std::string>{env.controld, "--config", files_.controld},
      spec.dir + "/controld.log");
  if (!op_->wait_status([](const msg::Status&) { return true; }, 15s))
    fail("no status from ildvs-controld in 15 s", "controld");
  if (!spec.servo) return;
  if (spec.real_perception) {
    start_perception();
  } else {
    ScriptedScene scene{scripted_object(env.world), env.world.camera.intrinsics, env.world.camera.ee_T_cam,
                        30.0};
    scripted_ = std::make_unique<ScriptedFeatures>(settings_, scene);
    // Faults that number a sample relative to the last one need a few behind them (3 behind sample 2 would
    // wrap to 2^64 - 1).
    if (!op_->wait_status([](const msg::Status& s) { return s.last_feature_seq >= 10; }, 10s))
      fail("the controller took no 10 scripted features samples in 10 s", "controld");
  }
  const double timeout_s = files_.features_timeout_s;
  const auto fresh = [timeout_s](const msg::Status& s) {
    return s.perception_alive && s.features_valid && s.last_feature_seq > 0 && s.feature_age_s >= 0.0 &&
           s.feature_age_s < timeout_s;
  };
  const auto arm = op_->command("arm", 5s);
  if (!arm || arm->ack_result != ACCEPTED) fail("arm was not accepted", "controld");
  for (int attempt = 0;; ++attempt) {
    op_->mark();
    if (!op_->wait_status(fresh, 20s)) fail("the controller reports no fresh features in 20 s", "perception");
    const auto ack = op_->command("start", 5s);
    if (ack && ack->ack_result == ACCEPTED) break;
    if (attempt == 2) fail("start was not accepted", "controld");
  }
  if (!op_->wait_status([](const msg::Status& s) { return s.state == SERVOING; }, 5s))
    fail("the controller did not servo", "controld");
}

FaultRig::~FaultRig() {
  stop_controller();
  perception_.reset();
  scripted_.reset();
  simrobot_.reset();
}

int FaultRig::stop_controller() {
  if (!controld_) return -1;
  bool killed = false;
  const int code = controld_->stop(10s, killed);
  return killed ? -1 : code;
}

void FaultRig::start_perception() {
  const std::string log = spec_.dir + "/perception" +
                          (perception_starts_ > 0 ? "-" + std::to_string(perception_starts_) : "") + ".log";
  ++perception_starts_;
  perception_.reset();
  perception_ = std::make_unique<SupervisedProcess>(
      "ildvs-perception", std::vector<std::string>{env_.perception, "--config", files_.perception}, log);
}

std::string FaultRig::log_tail(const std::string& process) const {
  const SupervisedProcess* p = process == "controld"     ? controld_.get()
                               : process == "perception" ? perception_.get()
                                                         : simrobot_.get();
  if (process == "perception" && !p) return "(the scripted features writer)";
  return p ? tools::log_tail(p->log_path()) : "";
}

}  // namespace ildvs::tools::fault
