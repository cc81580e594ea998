// The demonstration a closed-loop demo reproduces: start where the demonstration started, servo to its final
// (squared) box, and compare the end pose with the demonstrated one. Also the demonstrations as the views the
// scene fit uses. Pure functions over the demonstration file's contents (node_train/demo_csv.hpp reads it).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/box_features.hpp"
#include "node_train/demo_csv.hpp"
#include "sim/scene_file.hpp"
#include "sim/scene_fit.hpp"

namespace ildvs::demo {

struct DemoTask {
  std::string source;    // the demonstration file
  int demo_index = 0;    // which demonstration (0-based, file order)
  int start_step = 0;    // the sample the robot starts at (0: the demonstration's start)
  Pose start;            // that sample's pose: where the robot starts
  Pose goal;             // its last pose: the demonstrated final pose
  Box desired_box_px;    // its last detector box, squared (docs/design.md §3.1): the desired features s*
  Box final_raw_box_px;  // that detector box as recorded (clipped to the image, not squared)
  std::vector<std::vector<Pose>> paths;  // every demonstration's poses, for plots
};

// Throws std::invalid_argument naming the index or step when it is out of range.
DemoTask make_demo_task(const node_train::DemoSet& demos, int demo_index, double image_width,
                        double image_height, int start_step = 0);

// The desired box as the simulated camera sees it from the demonstrated final pose: the visible part of the
// object's silhouette, squared. In the simulation this is the goal consistent with the demonstrated pose (a
// detector there reports it), whereas the recorded box differs from it by the world's fit to the recorded
// boxes (the cup's: 31 px for demonstration 0), and servoing to the recorded box would land that much away
// from the demonstrated pose. nullopt when the object is not in view from there.
std::optional<Box> rendered_goal_box(const DemoTask& task, const sim::SimWorld& world);

// How far the desired box lies inside the image: the smallest distance from its edges to the image's (px),
// negative when it reaches outside (a squared box of an object the border clips).
double goal_margin_px(const DemoTask& task, double image_width, double image_height);

// Every `stride`-th sample of every demonstration (and each one's last) as a view: pose and raw box in
// pixels. With pose_lag_steps = L the box of step i is paired with the pose of step i − L (the first pose
// before step L): a box that was recorded L samples late.
std::vector<sim::ViewSample> view_samples(const node_train::DemoSet& demos, double image_width,
                                          double image_height, int stride, int pose_lag_steps = 0);

}  // namespace ildvs::demo
