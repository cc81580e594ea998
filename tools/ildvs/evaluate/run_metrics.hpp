// The paper's metrics of one run, from its trace and final pose (eval/metrics.hpp, eval/drop_model.hpp), the
// same computation for both run modes.
#pragma once

#include "run_types.hpp"

namespace ildvs::tools::evaluate {

// The task's world with the object where the run put it.
sim::SimWorld world_for(const TaskSetup& setup, const Pose& base_T_object);

// η a perfect detector sees from base_T_ee: the squared visible box against the desired corners; NaN when
// the object is not (entirely in front of the camera and partly) in view.
double seen_eta_px(const sim::SimWorld& world, const Pose& base_T_ee, const CornerFeatures& desired);

// Fills the result's metrics (η, δ, ε, time to converge, drop) from its trace and final pose.
void compute_metrics(const TaskSetup& setup, RunResult& result, double converge_eta_px);

}  // namespace ildvs::tools::evaluate
