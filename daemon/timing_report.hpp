// The loop's timing since start as JSON, for the jitter benchmark (tools/bench-controld).
#pragma once

#include <string>

#include "control_loop.hpp"
#include "rt_setup.hpp"

namespace ildvs::controld {

void write_timing_report(const std::string& path, const ControlLoop& loop, const RtReport& rt);

}  // namespace ildvs::controld
