#include "node_train/robustness.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/box_features.hpp"
#include "core/so3.hpp"
#include "node/node_integrator.hpp"
#include "node_train/fork_join.hpp"

namespace ildvs::node_train {
namespace {

StartOutcome run_one(const node::NodeModel& model, node::NodeIntegrator& node, const DemoSet& demos,
                     const PerturbedStart& s, double dt, long periods, const RobustnessOptions& o) {
  StartOutcome out;
  out.demo = s.demo;
  const NodeFeatures f0 = node_features(square(s.box_px), model.image_width, model.image_height);
  if (node.reset(f0, s.base_T_ee) != Status::ok) {
    out.failed = true;
    return out;
  }
  auto look = [&](double t) {
    const node::EnvelopeCheck c = node::check_envelope(model.envelope, node.state());
    out.min_weight = std::min(out.min_weight, c.weight);
    out.outside_bounds = out.outside_bounds || !c.inside;
    if (c.weight <= 0.0 && !out.left_envelope) {
      out.left_envelope = true;
      out.left_at_s = t;
      out.left_block = c.block;
    }
  };
  look(0.0);
  node::NodeStep step;
  for (long k = 1; k <= periods; ++k) {
    step = node.step(dt);
    if (step.status != Status::ok) {
      out.failed = true;
      break;
    }
    look(static_cast<double>(k) * dt);
  }
  const DemoSample& last = demos.demos[static_cast<std::size_t>(s.demo)].samples.back();
  out.end_pose = node.state_map().pose(node.state());
  out.end = final_pose_error(out.end_pose, o.common_goal.value_or(Pose{last.position_m, last.orientation}));
  out.reached =
      !out.failed && out.end.position_cm <= o.max_position_cm && out.end.angle_deg <= o.max_angle_deg;
  return out;
}

}  // namespace

Pose task_goal(const DemoSet& demos) {
  if (demos.demos.empty()) throw std::invalid_argument("task goal: no demonstrations");
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::vector<Eigen::Quaterniond> orientations;
  for (const auto& d : demos.demos) {
    position += d.samples.back().position_m / static_cast<double>(demos.demos.size());
    orientations.push_back(d.samples.back().orientation);
  }
  return {position, mean_orientation(orientations)};
}

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double frac = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] + frac * (v[i + 1] - v[i]) : v[i];
}

}  // namespace

std::vector<StartOutcome> run_starts(const node::NodeModel& model, const DemoSet& demos,
                                     const std::vector<PerturbedStart>& starts, const RobustnessOptions& o,
                                     const std::function<void(std::size_t)>& progress) {
  const double dt = o.dt_s > 0.0 ? o.dt_s : 1.0 / model.demo_rate_hz;
  const double duration = o.duration_s > 0.0 ? o.duration_s : (model.demo_samples - 1.0) / model.demo_rate_hz;
  if (!std::isfinite(dt) || !std::isfinite(duration) || o.dt_s < 0.0 || o.duration_s < 0.0 ||
      dt * model.tau_per_second() > node::NodeIntegrator::kMaxSubsteps * model.tau_step() * (1.0 + 1e-9)) {
    throw std::invalid_argument("robustness: bad period or duration");
  }
  if (o.threads < 1) throw std::invalid_argument("robustness: threads must be at least 1");
  for (const auto& s : starts) {
    if (s.demo < 0 || s.demo >= static_cast<int>(demos.demos.size()))
      throw std::invalid_argument("robustness: start names a demonstration that is not in the set");
  }
  const long periods = std::max(1L, std::lround(duration / dt));
  std::vector<StartOutcome> out(starts.size());
  const int threads = std::clamp(o.threads, 1, std::max(1, static_cast<int>(starts.size())));
  ForkJoin pool(threads);
  // Chunks so that progress is reported while the work goes on; each start's result depends only on itself.
  const std::size_t chunk = static_cast<std::size_t>(threads) * 8;
  std::vector<node::NodeIntegrator> nodes;
  for (int i = 0; i < threads; ++i)
    nodes.emplace_back(model);
  for (std::size_t begin = 0; begin < starts.size(); begin += chunk) {
    const std::size_t end = std::min(starts.size(), begin + chunk);
    pool.run([&](int t) {
      for (std::size_t i = begin + static_cast<std::size_t>(t); i < end;
           i += static_cast<std::size_t>(threads))
        out[i] = run_one(model, nodes[static_cast<std::size_t>(t)], demos, starts[i], dt, periods, o);
    });
    if (progress) progress(end);
  }
  return out;
}

RobustnessSummary summarise(const std::vector<StartOutcome>& outcomes, int demo) {
  RobustnessSummary s;
  std::vector<double> cm, deg;
  for (const auto& o : outcomes) {
    if (demo >= 0 && o.demo != demo) continue;
    ++s.starts;
    s.reached += o.reached;
    s.left += o.left_envelope;
    s.unflagged += !o.reached && !o.left_envelope;
    s.failed += o.failed;
    cm.push_back(o.end.position_cm);
    deg.push_back(o.end.angle_deg);
  }
  s.median_cm = quantile(cm, 0.5), s.p95_cm = quantile(cm, 0.95);
  s.median_deg = quantile(deg, 0.5), s.p95_deg = quantile(deg, 0.95);
  s.max_cm = cm.empty() ? 0.0 : *std::max_element(cm.begin(), cm.end());
  s.max_deg = deg.empty() ? 0.0 : *std::max_element(deg.begin(), deg.end());
  return s;
}

}  // namespace ildvs::node_train
