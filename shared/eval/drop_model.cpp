#include "eval/drop_model.hpp"

#include <cmath>

#include "core/frames.hpp"

namespace ildvs::eval {

bool is_valid(const DropModel& m) {
  return m.tool_offset_m.allFinite() && std::isfinite(m.cup_inner_radius_m) && std::isfinite(m.rim_width_m) &&
         std::isfinite(m.cup_height_m) && std::isfinite(m.object_radius_m) && m.cup_inner_radius_m > 0.0 &&
         m.rim_width_m >= 0.0 && m.cup_height_m > 0.0 && m.object_radius_m > 0.0 &&
         m.object_radius_m < m.cup_inner_radius_m;
}

DropResult score_drop(const Pose& base_T_ee, const Eigen::Vector2d& cup_axis_xy, double table_z,
                      const DropModel& m) {
  DropResult r;
  r.release = transform_point(base_T_ee, m.tool_offset_m);
  r.offset_m = r.release.head<2>() - cup_axis_xy;
  r.distance_m = r.offset_m.norm();
  if (!r.release.allFinite()) return r;
  const double rim_top = table_z + m.cup_height_m;
  if (r.release.z() - m.object_radius_m < rim_top) {
    r.outcome = DropOutcome::too_low;
  } else if (r.distance_m + m.object_radius_m <= m.cup_inner_radius_m) {
    r.outcome = DropOutcome::clean;
    r.score_pct = 100.0;
  } else if (r.distance_m <= m.cup_inner_radius_m) {
    r.outcome = DropOutcome::rim;  // touches the rim, but its centre is over the opening: it falls in
    r.score_pct = 50.0;
  }
  return r;
}

}  // namespace ildvs::eval
