// The configuration files of one `ildvs demo` run, written into its output folder from the shipped templates
// (config/controld.yaml, config/perception-sim.yaml, config/dds.yaml) and the task. Each fact has one source:
// the camera (intrinsics and hand-eye) and the object come from the world file, the start pose and the
// desired box from the demonstration, everything else from the templates. The files are kept with the run,
// so every process's configuration can be read back and re-run by hand.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "demo/demo_task.hpp"
#include "sim/scene_file.hpp"
#include "vision/detector_faults.hpp"

namespace ildvs::tools {

struct DemoConfigInputs {
  std::string out_dir;       // absolute
  std::string config_dir;    // the shipped templates (the checkout's config/)
  std::string dds_settings;  // DDS settings file to start from
  int domain = -1;           // overrides its domain_id when ≥ 0
  std::string world_file;    // absolute
  sim::SimWorld world;       // read from world_file
  demo::DemoTask task;
  std::string class_name;   // the object's detector class (the task's name)
  std::string scheme;       // dvs | iil | ildvs
  std::string sigma_split;  // full | paper
  // object-size (from the box and the object's size) | constant (the authors' Z = 0.17 m) | table-plane (the
  // ray through the box centre to the object's mid-height plane; docs/design.md §3.2)
  std::string depth = "table-plane";
  std::string interaction;    // corner_points | squared_box (docs/design.md §3.2); empty: the template's
  std::optional<Pose> start;  // where the robot starts, when not the demonstration's start
  // The robot: the in-process loopback robot, ildvs-simrobot on the UDP bus (the controller's and the robot's
  // ports) or on a SocketCAN interface (pose protocol, classic CAN).
  std::string bus_backend = "loopback";  // loopback | udp | socketcan
  int udp_local_port = 0, udp_peer_port = 0;
  std::string can_interface;  // socketcan: vcan0, can0, ...
  // > 0: both robot feedback watchdogs on the UDP or SocketCAN bus (robot.feedback_timeout_s and
  // bus.feedback_timeout_ms; else the template's)
  double bus_feedback_timeout_s = 0.0;
  // The loop's timing watchdog for a run on a workstation or a shared VM without an RT kernel, where the
  // robot PC's bound (config/controld.yaml: 3 periods) would fault on the host's scheduling rather than on
  // ildvs: a cycle later than this (or than the bus feedback watchdog above, whichever is longer) is a fault,
  // and so are this many overruns within the template's window. The run's controld.yaml says what was used.
  double max_late_s = 0.25;
  std::uint32_t overrun_fault_count = 500;
  int rt_priority = -1;  // ≥ 0: rt.priority (0: SCHED_OTHER, for a one-CPU guest); else the template's
  int rt_cpu = -1;       // ≥ 0: rt.cpu, the CPU the control thread is pinned to; else the template's
  vision::DetectorFaults faults;     // injected by perception (off unless any() is true)
  bool annotate = true;              // perception writes annotated frames (frames_dir)
  std::string model_file;            // absolute; empty for dvs
  double workspace_margin_m = 0.15;  // the workspace: every demonstration's box grown by this
  // Read every written file back through its schema (model file included) before returning; off only for a
  // fault that hands the process a file it must refuse itself.
  bool check_written = true;
};

// The inputs as every run starts them (`ildvs demo`, `evaluate`, `fault`): its folder, the templates in
// `source_dir`/config, the DDS settings and domain, the world and the task, the object's class, the scheme
// and the σ split; everything else as defaulted above, for the caller to set.
DemoConfigInputs demo_config_inputs(std::string out_dir, const std::string& source_dir,
                                    std::string dds_settings, int domain, std::string world_file,
                                    sim::SimWorld world, demo::DemoTask task, std::string class_name,
                                    std::string scheme, std::string sigma_split);

struct DemoConfigFiles {
  std::string dds;
  std::string controld;
  std::string perception;
  std::string frames_dir;  // annotated frames (perception writes them)
  // The controller's switch thresholds and convergence threshold as written (for the plots).
  double e0_px = 0.0, e1_px = 0.0, converge_eta_px = 0.0, lambda_per_s = 0.0;
  double features_timeout_s = 0.0;  // features.timeout_s: older accepted features do not count as fresh
};

// Throws std::runtime_error naming the file that cannot be read or written.
DemoConfigFiles write_demo_configs(const DemoConfigInputs& inputs);

}  // namespace ildvs::tools
