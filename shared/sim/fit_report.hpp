// The box residuals of a fitted world, by demonstration and by phase of the motion (its quarters in time),
// for the world file's header and the fit's diagnosis: where a world explains the recorded boxes and where
// not.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sim/scene_fit.hpp"

namespace ildvs::sim {

struct ResidualStats {
  double rms_px = 0.0;  // over the box coordinates
  double max_px = 0.0;
  int views = 0;
};

struct DemoResiduals {
  int demo = 0;
  ResidualStats all;
  std::array<ResidualStats, 4> quarters;  // by step: the first quarter of the demonstration's samples, ...
  double final_max_px = 0.0;              // the worst coordinate of its last view
};

// One entry per demonstration present in `views`, in demonstration order.
std::vector<DemoResiduals> residuals_by_demo(const Scene& scene, const CameraIntrinsics& camera,
                                             const Pose& ee_T_cam, const std::vector<ViewSample>& views);

// "demo 0: rms 2.79 px, worst 6.7 px, final box within 2.0 px; by quarter rms 2.1/3.0/2.5/2.2, worst
// 5.0/6.7/4.1/3.3" per line.
std::string format_residuals(const std::vector<DemoResiduals>& demos);

}  // namespace ildvs::sim
