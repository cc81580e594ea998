#include "sim/fit_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace ildvs::sim {
namespace {

struct Accumulator {
  double squares = 0.0;
  double worst = 0.0;
  int views = 0;
  void add(const Eigen::Vector4d& r) {
    squares += r.squaredNorm();
    worst = std::max(worst, r.cwiseAbs().maxCoeff());
    ++views;
  }
  ResidualStats stats() const { return {views ? std::sqrt(squares / (4.0 * views)) : 0.0, worst, views}; }
};

}  // namespace

std::vector<DemoResiduals> residuals_by_demo(const Scene& scene, const CameraIntrinsics& camera,
                                             const Pose& ee_T_cam, const std::vector<ViewSample>& views) {
  std::map<int, int> last_step;
  for (const auto& v : views)
    last_step[v.demo] = std::max(last_step[v.demo], v.step);
  const ObjectSilhouette object(scene);
  std::map<int, Accumulator> all;
  std::map<int, std::array<Accumulator, 4>> quarters;
  std::map<int, std::pair<int, double>> final_view;  // step, worst coordinate
  for (const auto& v : views) {
    const Eigen::Vector4d r = box_residual(object, camera, ee_T_cam, v);
    all[v.demo].add(r);
    const int q = std::min(3, 4 * v.step / (last_step[v.demo] + 1));
    quarters[v.demo][static_cast<std::size_t>(q)].add(r);
    auto& f = final_view[v.demo];
    if (v.step >= f.first) f = {v.step, r.cwiseAbs().maxCoeff()};
  }
  std::vector<DemoResiduals> out;
  for (const auto& [demo, acc] : all) {
    DemoResiduals d;
    d.demo = demo;
    d.all = acc.stats();
    for (std::size_t q = 0; q < 4; ++q)
      d.quarters[q] = quarters[demo][q].stats();
    d.final_max_px = final_view[demo].second;
    out.push_back(d);
  }
  return out;
}

std::string format_residuals(const std::vector<DemoResiduals>& demos) {
  std::string out;
  char line[256];
  for (const auto& d : demos) {
    const auto& q = d.quarters;
    std::snprintf(line, sizeof line,
                  "demo %d: rms %.2f px, worst %.1f px, final box within %.1f px; by quarter rms "
                  "%.1f/%.1f/%.1f/%.1f, worst %.0f/%.0f/%.0f/%.0f\n",
                  d.demo, d.all.rms_px, d.all.max_px, d.final_max_px, q[0].rms_px, q[1].rms_px, q[2].rms_px,
                  q[3].rms_px, q[0].max_px, q[1].max_px, q[2].max_px, q[3].max_px);
    out += line;
  }
  return out;
}

}  // namespace ildvs::sim
