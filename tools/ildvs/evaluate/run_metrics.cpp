#include "run_metrics.hpp"

#include <cmath>
#include <limits>

#include "core/box_features.hpp"
#include "core/frames.hpp"
#include "eval/metrics.hpp"
#include "sim/scene.hpp"

namespace ildvs::tools::evaluate {

sim::SimWorld world_for(const TaskSetup& setup, const Pose& base_T_object) {
  sim::SimWorld w = setup.world;
  w.scene.object.position_m = base_T_object.position.head<2>();
  const Eigen::Vector3d x = base_T_object.orientation * Eigen::Vector3d::UnitX();
  w.scene.object.yaw_rad = std::atan2(x.y(), x.x());
  return w;
}

double seen_eta_px(const sim::SimWorld& world, const Pose& base_T_ee, const CornerFeatures& desired) {
  const auto box =
      sim::visible_box(world.scene, world.camera.intrinsics, compose(base_T_ee, world.camera.ee_T_cam));
  if (!box) return std::numeric_limits<double>::quiet_NaN();
  return (corner_features(square(*box)) - desired).norm();
}

void compute_metrics(const TaskSetup& setup, RunResult& r, double converge_eta_px) {
  const RunSpec& s = r.spec;
  const auto fresh = [&r](const TraceSample& t) {
    return t.features_valid && t.feature_age_s >= 0.0 && t.feature_age_s <= r.feature_timeout_s;
  };
  r.eta_px = !r.trace.empty() && fresh(r.trace.back()) ? r.trace.back().eta_px
                                                       : std::numeric_limits<double>::quiet_NaN();
  r.delta_cm = s.position.trained() ? eval::position_error_cm(r.final_pose, setup.goal_demo.goal)
                                    : std::numeric_limits<double>::quiet_NaN();
  r.epsilon_deg = eval::relative_orientation_error_deg(r.final_pose, s.base_T_object, setup.goal_demo.goal,
                                                       sim::base_T_object(setup.world.scene));
  std::vector<double> t, eta;
  for (const auto& p : r.trace) {
    t.push_back(p.t_s);
    eta.push_back(fresh(p) ? p.eta_px : std::numeric_limits<double>::quiet_NaN());
  }
  r.t_converge_s = eval::time_to_converge_s(t, eta, converge_eta_px).value_or(-1.0);
  if (setup.scores_drops)
    r.drop = eval::score_drop(r.final_pose, s.base_T_object.position.head<2>(),
                              setup.world.scene.table.height_m, setup.drop);
}

}  // namespace ildvs::tools::evaluate
