// One fault's set-up over the real processes: ildvs-controld with the mouse task's configuration (DVS: no
// model needed), the robot in the controller (loopback) or ildvs-simrobot on the UDP bus, and the features
// from ildvs-perception on the rendered sim camera or from the suite's own scripted writer. The rig arms and
// starts the controller and returns once it servos, so a fault is injected into a moving robot; the
// destructor stops everything, the controller first (it decelerates and disables the robot).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "controld_config.hpp"
#include "demo/demo_task.hpp"
#include "runs/demo_configs.hpp"
#include "runs/demo_operator.hpp"
#include "runs/supervised_process.hpp"
#include "scripted_features.hpp"
#include "sim/scene_file.hpp"

namespace ildvs::tools::fault {

// What every fault's rig is built from: the programs, the task, the DDS domain.
struct FaultEnv {
  std::string controld, perception, simrobot, ildvs;  // executables
  std::string source_dir;                             // config/ and data/ (the checkout or share/ildvs)
  std::string dds_settings;                           // the DDS settings to start from
  int domain = -1;                                    // ≥ 0: every process on this domain
  std::string world_file;                             // absolute
  sim::SimWorld world;
  demo::DemoTask task;
};

// Throws std::runtime_error naming the file it cannot read.
FaultEnv make_fault_env(const std::string& source_dir, const std::string& dds_settings, int domain);

// The run configs' inputs every fault starts from: the task, its world, the DDS domain, annotation off; the
// folder `dir` created.
DemoConfigInputs fault_config_inputs(const FaultEnv& env, const std::string& dir, const std::string& scheme);

struct RigSpec {
  std::string dir;                          // absolute: configs, logs and status.jsonl of this fault
  bool real_perception = false;             // ildvs-perception on the sim camera, else the scripted writer
  bool udp_robot = false;                   // ildvs-simrobot on the UDP bus, else the loopback robot
  std::string can_interface;                // nonempty: ildvs-simrobot on this SocketCAN interface instead
  bool start_robot = true;                  // false: no ildvs-simrobot on the UDP or CAN bus (nobody answers)
  bool servo = true;                        // false: only start the controller (and the robot), no arm/start
  int rt_priority = -1;                     // ≥ 0: the control thread's rt.priority (0 in a one-CPU guest)
  std::vector<std::string> simrobot_flags;  // its fault injection (--silent-after 1, ...)
  double feedback_timeout_s = 0.0;          // > 0: the robot feedback watchdogs on the UDP bus
  int controller_cpu = -1;                  // ≥ 0: the control thread pinned to this CPU (rt.cpu)
};

class FaultRig {
 public:
  // Writes the configs, starts the processes, arms and starts. Throws std::runtime_error saying which step
  // failed, with the log tail of the process concerned.
  FaultRig(const FaultEnv& env, const RigSpec& spec);
  ~FaultRig();
  FaultRig(const FaultRig&) = delete;
  FaultRig& operator=(const FaultRig&) = delete;

  DemoOperator& op() { return *op_; }
  ScriptedFeatures& scripted() { return *scripted_; }  // only without real_perception
  SupervisedProcess& controld() { return *controld_; }
  SupervisedProcess& perception() { return *perception_; }  // only with real_perception
  // Starts ildvs-perception on the rig's configuration; one still running is stopped (SIGTERM) and reaped
  // first.
  void start_perception();
  const controld::ControldConfig& controller_config() const { return config_; }
  const DemoConfigFiles& files() const { return files_; }
  const dds::Settings& dds_settings() const { return settings_; }
  // The last part of a process's log.
  std::string log_tail(const std::string& process) const;
  // The controller's exit code after SIGTERM (it decelerates first); -1 when it had to be killed.
  int stop_controller();

 private:
  const FaultEnv& env_;
  RigSpec spec_;
  DemoConfigFiles files_;
  controld::ControldConfig config_;
  dds::Settings settings_;
  std::unique_ptr<DemoOperator> op_;
  std::unique_ptr<SupervisedProcess> simrobot_, controld_, perception_;
  std::unique_ptr<ScriptedFeatures> scripted_;
  int perception_starts_ = 0;
};

}  // namespace ildvs::tools::fault
