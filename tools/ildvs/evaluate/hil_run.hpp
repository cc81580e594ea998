// `ildvs evaluate --mode hil`: one run over the real processes, as on the robot PC: ildvs-perception on the
// sim camera, ildvs-controld at 1 kHz (its RT thread SCHED_FIFO where permitted), both over Cyclone DDS, and
// ildvs-simrobot on the UDP robot bus in the pose protocol, in real time (tools/ildvs/runs/live_run.hpp). The
// trace comes from rt/ildvs/status (100 Hz), the metrics from the final measured pose, as in process.
#pragma once

#include "plan.hpp"

namespace ildvs::tools::evaluate {

struct HilPrograms {
  std::string controld;
  std::string perception;
  std::string simrobot;
};

RunResult run_hil(RunSpec spec, const TaskSetup& setup, const PlanOptions& options,
                  const HilPrograms& programs);

}  // namespace ildvs::tools::evaluate
