#include "demo/demo_task.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/frames.hpp"

namespace ildvs::demo {
namespace {

Box box_px(const node_train::DemoSample& s, double w, double h) {
  const auto& b = s.bbox_normalised;
  return {b[0] * w, b[1] * h, b[2] * w, b[3] * h};
}

Pose pose(const node_train::DemoSample& s) {
  return {s.position_m, s.orientation};
}

}  // namespace

DemoTask make_demo_task(const node_train::DemoSet& demos, int index, double w, double h, int start_step) {
  if (index < 0 || index >= static_cast<int>(demos.demos.size())) {
    throw std::invalid_argument(demos.source + ": no demonstration " + std::to_string(index) +
                                " (the file has " + std::to_string(demos.demos.size()) +
                                ", numbered from 0)");
  }
  const auto& samples = demos.demos[static_cast<std::size_t>(index)].samples;
  if (samples.empty())
    throw std::invalid_argument(demos.source + ": demonstration " + std::to_string(index) + " is empty");
  if (start_step < 0 || start_step >= static_cast<int>(samples.size())) {
    throw std::invalid_argument(demos.source + ": demonstration " + std::to_string(index) + " has no step " +
                                std::to_string(start_step) + " (it has " + std::to_string(samples.size()) +
                                ")");
  }
  DemoTask t;
  t.source = demos.source;
  t.demo_index = index;
  t.start_step = start_step;
  t.start = pose(samples[static_cast<std::size_t>(start_step)]);
  t.goal = pose(samples.back());
  t.final_raw_box_px = box_px(samples.back(), w, h);
  t.desired_box_px = square(t.final_raw_box_px);
  for (const auto& d : demos.demos) {
    std::vector<Pose> path;
    path.reserve(d.samples.size());
    for (const auto& s : d.samples)
      path.push_back(pose(s));
    t.paths.push_back(std::move(path));
  }
  return t;
}

std::optional<Box> rendered_goal_box(const DemoTask& t, const sim::SimWorld& world) {
  const auto box =
      sim::visible_box(world.scene, world.camera.intrinsics, compose(t.goal, world.camera.ee_T_cam));
  if (!box) return std::nullopt;
  return square(*box);
}

double goal_margin_px(const DemoTask& t, double w, double h) {
  const Box& b = t.desired_box_px;
  return std::min({b.u_min, b.v_min, w - b.u_max, h - b.v_max});
}

std::vector<sim::ViewSample> view_samples(const node_train::DemoSet& demos, double w, double h, int stride,
                                          int lag) {
  if (stride < 1) throw std::invalid_argument("view_samples: stride must be at least 1");
  std::vector<sim::ViewSample> out;
  for (std::size_t d = 0; d < demos.demos.size(); ++d) {
    const auto& samples = demos.demos[d].samples;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (i % static_cast<std::size_t>(stride) != 0 && i + 1 != samples.size()) continue;
      const auto posed = static_cast<std::size_t>(
          std::clamp(static_cast<long>(i) - lag, 0L, static_cast<long>(samples.size()) - 1));
      out.push_back(
          {pose(samples[posed]), box_px(samples[i], w, h), static_cast<int>(d), static_cast<int>(i)});
    }
  }
  return out;
}

}  // namespace ildvs::demo
