// Starts off the demonstrations, for measuring how a model behaves where it was not trained (issue 11):
// around each demonstration's first sample, a seeded random pose offset and the box the camera would see from
// there.
//
// Distribution (reproducible: a seed gives the same starts everywhere, core/rng.hpp):
// - position: p' = p + δ, δ uniform in the ball of radius position_radius_m (base frame);
// - orientation: q' = q ⊗ Exp_SO3(φ), φ uniform in the ball of radius angle_deg (a rotation about a uniformly
//   random axis through the end effector, in its own axes; the angle's density grows as θ², median 0.79·max);
// - box: the demonstration's recorded box plus the change a world model predicts between the demonstration's
//   pose and the perturbed one (`BoxFromPose`, e.g. the sim camera of config/sim/<task>.yaml), so an
//   unperturbed start gets exactly the recorded box. A start from which the object is not visible, or whose
//   moved box is empty, is drawn again (counted in `rejected`).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/box_features.hpp"
#include "node_train/demo_csv.hpp"

namespace ildvs::node_train {

struct PerturbationOptions {
  int starts_per_demo = 200;
  double position_radius_m = 0.05;
  double angle_deg = 15.0;
  std::uint64_t seed = 1;
};

// The box (pixels of image_width × image_height, not squared) of the object as a camera on an end effector at
// base_T_ee sees it; nullopt when it is not visible.
using BoxFromPose = std::function<std::optional<Box>(const Pose& base_T_ee)>;

struct PerturbedStart {
  int demo = 0;             // index in the DemoSet
  int index = 0;            // 0 … starts_per_demo − 1 within its demonstration
  Pose base_T_ee;           // metres
  Box box_px;               // what the detector would report (not squared)
  double offset_cm = 0.0;   // |δ|
  double offset_deg = 0.0;  // |φ|
};

struct PerturbedStarts {
  std::vector<PerturbedStart> starts;  // demo by demo
  int rejected = 0;                    // draws refused (object not visible, empty box)
};

// Throws std::invalid_argument for bad options (negative sizes, fewer than 1 start) or when box_at does not
// see the object from a demonstration's own first pose, and std::runtime_error when 1000 draws in a row are
// refused.
PerturbedStarts perturbed_starts(const DemoSet& demos, double image_width, double image_height,
                                 const BoxFromPose& box_at, const PerturbationOptions& options);

}  // namespace ildvs::node_train
