// The paper's success measure for the cup task (Table 1), as a model: the gripper opens at the final pose and
// the object it holds falls vertically from the release point (a tool offset in the end-effector frame) onto
// the cup. The paper scores 100 % when the object falls cleanly into the cup, 50 % when it hits the rim and
// falls in, 0 % otherwise; here "falls in" means its centre lands over the opening, and "cleanly" that its
// whole footprint does. A release below the rim's top (the gripper would be inside the cup or knock it over)
// scores 0. Pure geometry, no I/O.
#pragma once

#include <string_view>

#include "core/types.hpp"
#include "names/enum_names.hpp"

namespace ildvs::eval {

struct DropModel {
  double cup_inner_radius_m = 0.04;                         // the opening at the rim, inside
  double rim_width_m = 0.004;                               // the wall's thickness at the rim
  double cup_height_m = 0.09;                               // the rim's height above the table
  double object_radius_m = 0.01;                            // the falling object's footprint radius
  Eigen::Vector3d tool_offset_m = Eigen::Vector3d::Zero();  // release point in the end-effector frame
};

enum class DropOutcome : unsigned char { clean, rim, miss, too_low };

struct DropResult {
  Eigen::Vector3d release = Eigen::Vector3d::Zero();   // base frame
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();  // landing point minus the cup's axis, base x and y
  double distance_m = 0.0;                             // ‖offset‖
  DropOutcome outcome = DropOutcome::miss;
  double score_pct = 0.0;  // 100, 50 or 0
};

// cup_axis_xy: where the cup's axis meets the table (base x, y); table_z: the table's height.
DropResult score_drop(const Pose& base_T_ee, const Eigen::Vector2d& cup_axis_xy, double table_z,
                      const DropModel& model);

// Valid: finite, radii and height positive, the object smaller than the opening.
bool is_valid(const DropModel& model);

inline constexpr names::EnumName<DropOutcome> drop_outcome_names[] = {{DropOutcome::clean, "clean"},
                                                                      {DropOutcome::rim, "rim"},
                                                                      {DropOutcome::miss, "miss"},
                                                                      {DropOutcome::too_low, "too low"}};
static_assert(names::enum_names_complete(drop_outcome_names, DropOutcome::too_low));

constexpr std::string_view to_string(DropOutcome o) {
  return names::enum_name(drop_outcome_names, o);
}

}  // namespace ildvs::eval
