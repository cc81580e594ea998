// The pictures of one `ildvs demo` run: η and α over time, the end-effector path against the demonstrations
// (top and side views), the angle and distance to the demonstrated final pose over time; and the first and
// last annotated camera frames side by side.
#pragma once

#include <string>
#include <vector>

#include "demo/demo_task.hpp"
#include "demo/run_summary.hpp"

namespace ildvs::tools {

struct DemoPlotInputs {
  std::string title;
  double e0_px = 25.0, e1_px = 50.0, converge_eta_px = 2.0;
  double lambda_per_s = 0.5;   // the law's gain: the η panel draws η(0)·e^(−λt) beside the measured η
  double demo_rate_hz = 40.0;  // of the demonstrations, for their time axis
};

// Throws std::runtime_error naming the path when it cannot be written.
void write_demo_png(const std::string& path, const std::vector<demo::StatusPoint>& run,
                    const demo::DemoTask& task, const DemoPlotInputs& inputs);

// The first and the last image of `frames_dir` (name order) side by side, labelled; false when there are
// fewer than one image.
bool write_frames_png(const std::string& path, const std::string& frames_dir);

}  // namespace ildvs::tools
