#include "demo/demo_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/so3.hpp"
#include "plot/plot.hpp"

namespace ildvs::tools {
namespace {

const plot::Color kRun{214, 39, 40};
const plot::Color kDemo{150, 150, 150};
const plot::Color kChosen{31, 119, 180};

plot::Series path_series(const std::vector<Pose>& poses, int a, int b, std::string label, plot::Color c,
                         bool dashed, int thickness) {
  plot::Series s{std::move(label), {}, {}, c, dashed, thickness};
  for (const auto& p : poses) {
    s.x.push_back(p.position[a]);
    s.y.push_back(p.position[b]);
  }
  return s;
}

}  // namespace

void write_demo_png(const std::string& path, const std::vector<demo::StatusPoint>& run,
                    const demo::DemoTask& task, const DemoPlotInputs& in) {
  plot::Figure fig;
  fig.title = in.title;
  fig.columns = 2;
  plot::Panel eta{"image error (log)",
                  "time since start [s]",
                  "eta [px]",
                  {},
                  true,
                  false,
                  {in.e0_px, in.e1_px, in.converge_eta_px}};
  plot::Panel alpha{
      "weight of the large-projection law", "time since start [s]", "alpha", {}, false, false, {}};
  plot::Panel top{
      "end-effector path, top view (grey: demonstrations)", "x [m]", "y [m]", {}, false, true, {}};
  plot::Panel side{"end-effector path, side view", "x [m]", "z [m]", {}, false, true, {}};
  plot::Panel angle{
      "angle to the demonstrated final orientation", "time [s]", "angle [deg]", {}, false, false, {}};
  plot::Panel dist{
      "distance to the demonstrated final position", "time [s]", "distance [cm]", {}, false, false, {}};

  std::vector<Pose> run_path;
  plot::Series e{"eta", {}, {}, kRun}, a{"alpha", {}, {}, kRun};
  plot::Series ang{"run", {}, {}, kRun}, dst{"run", {}, {}, kRun};
  for (const auto& p : run) {
    if (p.t_s < 0.0) continue;
    e.x.push_back(p.t_s);
    e.y.push_back(p.eta_px);
    a.x.push_back(p.t_s);
    a.y.push_back(p.alpha);
    ang.x.push_back(p.t_s);
    ang.y.push_back(angle_between_deg(p.measured.orientation, task.goal.orientation));
    dst.x.push_back(p.t_s);
    dst.y.push_back((p.measured.position - task.goal.position).norm() * 100.0);
    run_path.push_back(p.measured);
  }
  if (!e.x.empty()) {
    // What the large-projection law promises from the first sample on (η̇ = −λη while α = 1).
    plot::Series law{"e^(-lambda t)", {}, {}, plot::Color{40, 40, 40}, true, 1};
    for (double t = e.x.front(); t <= e.x.back(); t += 0.1) {
      law.x.push_back(t);
      law.y.push_back(e.y.front() * std::exp(-in.lambda_per_s * (t - e.x.front())));
    }
    eta.series.push_back(law);
  }
  for (std::size_t d = 0; d < task.paths.size(); ++d) {
    const bool chosen = static_cast<int>(d) == task.demo_index;
    const std::string label = chosen ? "demo " + std::to_string(d) + " (task)"
                                     : (d == 0 || (d == 1 && task.demo_index == 0) ? "other demos" : "");
    const plot::Color c = chosen ? kChosen : kDemo;
    top.series.push_back(path_series(task.paths[d], 0, 1, label, c, true, chosen ? 2 : 1));
    side.series.push_back(path_series(task.paths[d], 0, 2, label, c, true, chosen ? 2 : 1));
    if (chosen) {
      plot::Series da{label, {}, {}, c, true}, dd{label, {}, {}, c, true};
      for (std::size_t i = 0; i < task.paths[d].size(); ++i) {
        const double t = static_cast<double>(i) / in.demo_rate_hz;
        da.x.push_back(t);
        da.y.push_back(angle_between_deg(task.paths[d][i].orientation, task.goal.orientation));
        dd.x.push_back(t);
        dd.y.push_back((task.paths[d][i].position - task.goal.position).norm() * 100.0);
      }
      angle.series.push_back(da);
      dist.series.push_back(dd);
    }
  }
  top.series.push_back(path_series(run_path, 0, 1, "run", kRun, false, 2));
  side.series.push_back(path_series(run_path, 0, 2, "run", kRun, false, 2));
  eta.series.push_back(e);
  alpha.series.push_back(a);
  angle.series.push_back(ang);
  dist.series.push_back(dst);
  fig.panels = {eta, alpha, top, side, angle, dist};
  plot::save_png(fig, path);
}

bool write_frames_png(const std::string& path, const std::string& frames_dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(frames_dir, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".jpg") files.push_back(e.path().string());
  }
  if (files.empty()) return false;
  std::sort(files.begin(), files.end());
  std::vector<cv::Mat> panels;
  for (const auto& [file, label] :
       {std::pair{files.front(), "first frame"}, std::pair{files.back(), "last frame"}}) {
    cv::Mat img = cv::imread(file, cv::IMREAD_COLOR);
    if (img.empty()) return false;
    cv::copyMakeBorder(img, img, 28, 0, 0, 4, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
    cv::putText(img, std::string(label) + ": " + fs::path(file).filename().string(), {8, 20},
                cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    panels.push_back(img);
  }
  if (panels[0].rows != panels[1].rows) return false;
  cv::Mat both;
  cv::hconcat(panels, both);
  if (!cv::imwrite(path, both)) throw std::runtime_error(path + ": cannot write");
  return true;
}

}  // namespace ildvs::tools
