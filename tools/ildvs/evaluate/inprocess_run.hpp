// `ildvs evaluate --mode inprocess`: one run of the closed loop inside this process, faster than real time
// and built from the real pieces: ildvs-controld's control loop (daemon/control_loop.hpp: the controller, the
// NODE, the safety gate) on its own config file, ildvs-perception's loop (render → detector → tracker →
// 50-frame filter) on its own config file, the daemon's screening of every features sample, and the loopback
// robot, all on one simulated clock at the controller's 1 kHz. What the processes add and this leaves out is
// DDS, the real clock and the OS scheduler; the perception latency from capture to the controller is a fixed
// parameter instead (the real processes measure 20–30 ms with the sim camera).
#pragma once

#include "run_types.hpp"

namespace ildvs::tools::evaluate {

struct InProcessOptions {
  double perception_latency_s = 0.025;  // capture → the controller has the sample
  double camera_fps = 30.0;
};

// Never throws for a run that goes wrong (the result says why); throws std::runtime_error for configs that
// cannot be read (a bug in the plan).
RunResult run_in_process(const RunSpec& spec, const TaskSetup& setup, const InProcessOptions& options);

}  // namespace ildvs::tools::evaluate
