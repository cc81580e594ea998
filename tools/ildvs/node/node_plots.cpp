#include "node/node_plots.hpp"

#include "core/so3.hpp"
#include "plot/plot.hpp"

namespace ildvs::tools {

void save_pose_tracks_png(const std::string& path, const std::string& title,
                          const std::vector<PoseTrack>& tracks, const Eigen::Quaterniond& goal,
                          const Eigen::Vector3d& goal_position) {
  plot::Figure fig;
  fig.title = title;
  fig.columns = 2;
  plot::Panel top{"top view", "x [cm]", "y [cm]", {}, false, true, {}};
  plot::Panel side{"side view", "x [cm]", "z [cm]", {}, false, true, {}};
  plot::Panel angle{"orientation: angle to the goal", "time [s]", "angle [deg]", {}, false, false, {}};
  plot::Panel distance{"position: distance to the goal", "time [s]", "distance [cm]", {}, false, false, {}};
  for (const auto& t : tracks) {
    const plot::Color c = plot::palette(t.color);
    plot::Series xy{t.label, {}, {}, c, t.dashed, 2}, xz{t.label, {}, {}, c, t.dashed, 2};
    plot::Series a{t.label, {}, {}, c, t.dashed, 2}, d{t.label, {}, {}, c, t.dashed, 2};
    for (std::size_t k = 0; k < t.poses.size(); ++k) {
      const Eigen::Vector3d p = 100.0 * t.poses[k].position;
      xy.x.push_back(p.x()), xy.y.push_back(p.y());
      xz.x.push_back(p.x()), xz.y.push_back(p.z());
      a.x.push_back(t.time_s[k]), a.y.push_back(angle_between_deg(t.poses[k].orientation, goal));
      d.x.push_back(t.time_s[k]), d.y.push_back(100.0 * (t.poses[k].position - goal_position).norm());
    }
    top.series.push_back(std::move(xy));
    side.series.push_back(std::move(xz));
    angle.series.push_back(std::move(a));
    distance.series.push_back(std::move(d));
  }
  fig.panels = {top, side, angle, distance};
  plot::save_png(fig, path);
}

void save_loss_png(const std::string& path, const std::string& title, const std::vector<float>& loss,
                   std::size_t window) {
  plot::Series raw{"iteration loss", {}, {}, plot::Color{170, 200, 230}, false, 1};
  plot::Series mean{"running mean (" + std::to_string(window) + ")", {}, {}, plot::palette(0), false, 2};
  double sum = 0.0;
  for (std::size_t i = 0; i < loss.size(); ++i) {
    raw.x.push_back(static_cast<double>(i + 1));
    raw.y.push_back(loss[i]);
    sum += loss[i];
    if (i >= window) sum -= loss[i - window];
    if (i + 1 >= std::min(window, loss.size())) {
      mean.x.push_back(static_cast<double>(i + 1));
      mean.y.push_back(sum / static_cast<double>(std::min(window, i + 1)));
    }
  }
  plot::Figure fig;
  fig.title = title;
  fig.panels = {plot::Panel{
      "training loss 1/2 sum |x - x_hat|^2 per segment", "iteration", "loss", {raw, mean}, true, false, {}}};
  fig.panel_width = 900;
  plot::save_png(fig, path);
}

}  // namespace ildvs::tools
