// The paper's per-run measures (Section 5, Table 1 and its bar charts), as pure functions of the final pose,
// the object's pose and the demonstration being reproduced:
//   η  the final image error, px: the controller's, its filtered features against the desired ones (defined
//      for IIL too, which receives the features it does not use; undefined once the object left the view);
//   δ  the final position error against the demonstrated final pose, cm (only where the object is where the
//      demonstrations were recorded: elsewhere the demonstrated pose is not the goal);
//   ε  the orientation error of the camera relative to the object against the demonstrated relative
//      orientation, as a full rotation angle in degrees (defined at any object pose; the paper's ε is the
//      half-angle norm ‖Log(q ⊗ q̄_g)‖ in radians: ε_deg = 2·ε·180/π);
// and the summary statistics of the tables: means with 95 % confidence intervals (Student's t).
#pragma once

#include <optional>
#include <span>

#include "core/types.hpp"

namespace ildvs::eval {

// ‖p − p_demo‖ in centimetres.
double position_error_cm(const Pose& base_T_ee, const Pose& demo_base_T_ee);

// The angle between object_R_ee and the demonstration's object_R_ee, degrees. The hand-eye rotation cancels,
// so this is also the camera's orientation error relative to the object.
double relative_orientation_error_deg(const Pose& base_T_ee, const Pose& base_T_object,
                                      const Pose& demo_base_T_ee, const Pose& demo_base_T_object);

// The first time from which η stays below `threshold_px` to the end of the series (nullopt if it never
// does, or ends above it). times and eta are paired samples in time order.
std::optional<double> time_to_converge_s(std::span<const double> times, std::span<const double> eta,
                                         double threshold_px);

struct MeanCi {
  double mean = 0.0;
  double half_width = 0.0;  // the 95 % interval is mean ± half_width (0 for fewer than 2 values)
  int n = 0;
};
// Over the finite values only (NaN marks "not defined for this run").
MeanCi mean_ci95(std::span<const double> values);

// Student's t quantile t_{0.975, dof} (dof ≥ 1).
double t975(int dof);

}  // namespace ildvs::eval
