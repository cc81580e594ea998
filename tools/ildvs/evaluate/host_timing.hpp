// Which failed runs say something about the machine rather than the scheme. Over the real processes (hil) on
// a loaded machine without a real-time kernel, the robot stand-in's feedback can arrive 50-100 ms late even
// with SCHED_FIFO on both ends (a shared VM's vCPU descheduled; loopback delivery deferred to a SCHED_OTHER
// softirq thread): the controller is right to fault on its robot-feedback watchdog or its overrun streak, but
// the run then measures the host, not DVS, IIL or IL-DVS. Such a run is repeated (cmd_evaluate's
// --host-retries) and the report says so; any other failure is the scheme's and counts as 0 %.
#pragma once

#include "run_types.hpp"

namespace ildvs::tools::evaluate {

// True when `r` did not complete and every fault bit it ended with is a host-timing one (robot feedback
// timeout, deadline overrun streak).
bool voided_by_host_timing(const RunResult& r);

}  // namespace ildvs::tools::evaluate
