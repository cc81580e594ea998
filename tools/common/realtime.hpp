// Real-time scheduling for the bus tools (ildvs bus-check, ildvs-simrobot): SCHED_FIFO and locked memory for
// the whole process when permitted. A 1 kHz exchange with a controller that runs SCHED_FIFO is only fair when
// the other end (a stand-in for a robot's RT controller) is not preempted by every build and test job on the
// machine. The daemon has its own, per-thread set-up (daemon/rt_setup).
#pragma once

#include <string>

namespace ildvs::tools {

// priority <= 0: leaves the process as it is and returns "". Otherwise one line saying what it got, for the
// tool to print (a refused SCHED_FIFO is not an error: CI and laptops run without the privilege).
std::string try_realtime(int priority);

}  // namespace ildvs::tools
