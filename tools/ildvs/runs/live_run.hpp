// One closed-loop run over the real processes, as an operator at the console runs it: start ildvs-controld
// (and ildvs-simrobot when the robot is on the UDP bus), then ildvs-perception on the sim camera, wait until
// the controller holds fresh features, arm, start, watch rt/ildvs/status until the run ends, stop everything
// with SIGTERM (the controller first: it decelerates and disables the robot). `ildvs demo` and `ildvs
// evaluate
// --mode hil` both run this; every status sample goes to <out_dir>/status.jsonl and each process logs to
// <out_dir>/<name>.log.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runs/demo_configs.hpp"
#include "runs/demo_operator.hpp"
#include "runs/supervised_process.hpp"

namespace ildvs::tools {

struct LiveRunConfig {
  DemoConfigFiles files;
  std::string out_dir;  // absolute
  std::string controld;
  std::string perception;
  // ildvs-simrobot and its arguments (--config FILE --initial-pose ...); empty: the controller's own bus
  // (loopback).
  std::string simrobot;
  std::vector<std::string> simrobot_args;
  double duration_s = 60.0;         // of servoing, from the start command
  bool stop_when_converged = true;  // end `settle_s` after the controller converged (the demo); else the
                                    // whole duration (the evaluation's fixed horizon)
  double settle_s = 1.0;
  // Called for every status sample received while servoing, with the seconds since the start.
  std::function<void(const msg::Status&, double t_s)> on_status;
};

struct LiveRunResult {
  bool started = false;
  std::string outcome;  // converged | duration | fault: <reason> | <process> exited | interrupted
  std::string error;    // why it did not start, with the failing process's log tail
  std::int64_t start_stamp_ns = 0;
  std::vector<ReceivedStatus> history;   // from the start command to the end (before the shutdown)
  DemoOperator::FeatureCounts features;  // features samples seen while servoing
  int controld_exit = -1, perception_exit = -1, simrobot_exit = -1;
  bool killed = false;  // a process needed SIGKILL
};

// Throws std::runtime_error when DDS cannot be set up or a process cannot be started.
LiveRunResult run_live(const LiveRunConfig& config);

// The last `bytes` of a log file (empty when it cannot be read).
std::string log_tail(const std::string& path, std::size_t bytes = 1500);

// Starts ildvs-simrobot (`argv`, its log at `log_path`) and returns once it says it listens ("simrobot:
// ready"): the controller's bus watchdog starts with its first frame, and a robot still starting up (seconds
// on a loaded machine) would be a feedback timeout before anything else happened. Throws std::runtime_error,
// with the log's tail, when it exits or is not ready within `timeout`.
std::unique_ptr<SupervisedProcess> start_simrobot(const std::vector<std::string>& argv,
                                                  const std::string& log_path,
                                                  std::chrono::milliseconds timeout);

}  // namespace ildvs::tools
