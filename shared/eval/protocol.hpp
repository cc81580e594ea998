// The evaluation protocol of the paper's comparison (Table 1), for any object layout: where the object is,
// where each trial starts, and the seeds that make every trial reproducible. Pure functions; the run modes
// (in-process, over the real processes) take their trials from here, so both see the same trials.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/camera.hpp"
#include "core/rng.hpp"
#include "core/types.hpp"

namespace ildvs::eval {

// An object placement: offset in the table plane from where the demonstrations were recorded.
struct ObjectOffset {
  double dx_m = 0.0;
  double dy_m = 0.0;
  double dyaw_deg = 0.0;  // about the table's normal, through the object's axis
  std::string label;      // "trained", "+x 15 cm", or the spec as given
  bool trained() const { return dx_m == 0.0 && dy_m == 0.0 && dyaw_deg == 0.0; }
};

// The paper's four novel positions, 15 cm off the trained one along the table's (robot base's) x and y axes.
std::vector<ObjectOffset> paper_positions();

// Parses `--positions`: items separated by ';', each `trained`, `paper` (the four novel positions) or
// `dx,dy[,dyaw_deg]` in metres and degrees. Throws std::invalid_argument naming the item and what is wrong
// (|dx|, |dy| ≤ 1 m, |dyaw| ≤ 180°, finite, no duplicates, at least one).
std::vector<ObjectOffset> parse_positions(const std::string& spec);

// The object's pose (footprint centre on the table, yaw about z) moved by an offset.
Pose offset_object(const Pose& base_T_object, const ObjectOffset& offset);

// Where a trial starts when the object is not where the demonstration saw it: the demonstration's start pose
// turned about the camera's optical centre, by the smallest rotation that shows the object's centre at the
// pixel where the demonstration's first frame showed it. The camera stays where the demonstration started and
// sees the object as it did, so the object is in view for any layout the start can see at all; an operator
// aims the camera at the object the same way. At the trained position this is the demonstration's own start.
// object_centre: a point at the object's centre (base frame) for the demonstration; moved_centre: the same
// point of the moved object.
Pose aimed_start(const Pose& demo_start_base_T_ee, const Pose& ee_T_cam, const Eigen::Vector3d& object_centre,
                 const Eigen::Vector3d& moved_centre);

// A trial's perturbation of its start pose: a position offset uniform in a ball and a rotation of uniform
// angle about a uniformly random axis, both applied about the end effector (base axes).
struct StartPerturbation {
  double position_m = 0.02;
  double angle_deg = 3.0;
};
Pose perturb_start(const Pose& start, const StartPerturbation& perturbation, Rng& rng);

// The seed of one trial: the same for every scheme (paired comparison), different across tasks, positions
// and trials.
std::uint64_t trial_seed(std::uint64_t base_seed, const std::string& task, std::size_t position_index,
                         int trial);

}  // namespace ildvs::eval
