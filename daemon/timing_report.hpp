// The loop's timing since start as JSON, for the jitter benchmark (tools/scripts/bench-controld).
#pragma once

#include <string>

#include "control_loop.hpp"
#include "rt/rt_setup.hpp"

namespace ildvs::controld {

void write_timing_report(const std::string& path, const ControlLoop& loop, const rt::Report& rt);

}  // namespace ildvs::controld
