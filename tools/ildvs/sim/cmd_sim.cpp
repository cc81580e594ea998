// `ildvs sim`: the closed-loop point-feature simulation. Four 3-D points (the corners of a square target)
// seen by an ideal camera that moves as the law commands, at the control rate. Runs classic IBVS, the
// switched large-projection law, and the switched law with a constant secondary task σ, and draws what
// happened.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "cli/args.hpp"
#include "core/frames.hpp"
#include "core/so3.hpp"
#include "plot/plot.hpp"
#include "sim/point_servo.hpp"
#include "subcommands.hpp"

namespace ildvs::tools {
namespace {

struct Case {
  std::string name;
  PrimaryLaw law;
  Scheme scheme;
  bool with_sigma;
  sim::PointServoResult result;
};

double deg(double d) {
  return d * std::numbers::pi / 180.0;
}

Twist parse_twist(const std::string& text) {
  std::stringstream in(text);
  Twist t;
  for (int i = 0; i < 6; ++i) {
    std::string item;
    if (!std::getline(in, item, ',')) throw std::invalid_argument("--sigma needs 6 comma-separated numbers");
    t(i) = std::stod(item);
  }
  if (!t.allFinite()) throw std::invalid_argument("--sigma has a non-finite value");
  return t;
}

double time_below(const sim::PointServoResult& r, double eta) {
  for (const auto& s : r.trace) {
    if (s.eta < eta) return s.t;
  }
  return NAN;
}

void write_csv(const std::string& path, const std::vector<Case>& cases) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << "case,t,x,y,z,qw,qx,qy,qz,eta_px,alpha,branch\n";
  for (const auto& c : cases) {
    for (const auto& s : c.result.trace) {
      const auto& p = s.world_T_cam;
      out << c.name << ',' << s.t << ',' << p.position.x() << ',' << p.position.y() << ',' << p.position.z()
          << ',' << p.orientation.w() << ',' << p.orientation.x() << ',' << p.orientation.y() << ','
          << p.orientation.z() << ',' << s.eta << ',' << s.alpha << ',' << to_string(s.branch) << '\n';
    }
  }
}

void write_png(const std::string& path, const std::vector<Case>& cases, const CornerFeatures& desired,
               const LawParams& law) {
  plot::Figure fig;
  fig.title = "ildvs sim: closed-loop visual servoing on four points";
  fig.columns = 2;
  plot::Panel eta{"error norm", "time [s]", "eta [px]", {}, true, false, {law.e0_px, law.e1_px}};
  plot::Panel top{"camera path, top view", "x [m]", "y [m]", {}, false, true, {}};
  plot::Panel side{"camera path, side view", "x [m]", "z [m]", {}, false, true, {}};
  plot::Panel image{
      "corner paths in the image (dashed: desired box)", "u [px]", "v [px]", {}, false, true, {}};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const plot::Color col = plot::palette(i);
    plot::Series e{c.name, {}, {}, col};
    plot::Series xy{c.name, {}, {}, col};
    plot::Series xz{c.name, {}, {}, col};
    std::array<plot::Series, 4> corners;
    for (int k = 0; k < 4; ++k)
      corners[k] = {k == 0 ? c.name : "", {}, {}, col, false, 1};
    for (const auto& s : c.result.trace) {
      e.x.push_back(s.t);
      e.y.push_back(s.eta);
      xy.x.push_back(s.world_T_cam.position.x());
      xy.y.push_back(s.world_T_cam.position.y());
      xz.x.push_back(s.world_T_cam.position.x());
      xz.y.push_back(s.world_T_cam.position.z());
      for (int k = 0; k < 4; ++k) {
        corners[k].x.push_back(s.features(2 * k));
        corners[k].y.push_back(-s.features(2 * k + 1));  // image v grows downwards
      }
    }
    eta.series.push_back(e);
    top.series.push_back(xy);
    side.series.push_back(xz);
    for (auto& k : corners)
      image.series.push_back(k);
  }
  plot::Series goal{"desired", {}, {}, plot::Color{0, 0, 0}, true, 1};
  for (int k : {0, 1, 2, 3, 0}) {
    goal.x.push_back(desired(2 * k));
    goal.y.push_back(-desired(2 * k + 1));
  }
  image.series.push_back(goal);
  image.y_label = "-v [px]";
  fig.panels = {eta, image, top, side};
  plot::save_png(fig, path);
}

}  // namespace

int sim_main(int argc, char** argv) {
  cli::ArgParser args(
      "ildvs sim",
      "Closed-loop visual-servoing simulation on four points (a 10 cm square target). Runs classic\n"
      "IBVS, the switched large-projection law (sigma = 0) and the switched law with a constant\n"
      "secondary task, prints a summary and writes a plot and a CSV trace.");
  double dx = 0.15, dy = -0.10, dz = -0.15, roll = 10, pitch = -15, yaw = 25;
  double distance = 0.4, duration = 12.0, rate = 1000.0, lambda = 1.0, e0 = 25.0, e1 = 50.0;
  std::string sigma_text = "0.03,-0.03,0,0,0,0.05";
  std::string out_dir = "out/sim";
  args.option("--dx", dx, "start offset from the goal along the goal camera's x [m]")
      .option("--dy", dy, "start offset along y [m]")
      .option("--dz", dz, "start offset along z (the optical axis) [m]")
      .option("--roll", roll, "start rotation about the goal camera's x [deg]")
      .option("--pitch", pitch, "start rotation about y [deg]")
      .option("--yaw", yaw, "start rotation about z [deg]")
      .option("--distance", distance, "goal distance of the camera from the target [m]")
      .option("--duration", duration, "simulated time [s]")
      .option("--rate", rate, "control rate [Hz]")
      .option("--lambda", lambda, "VS gain [1/s]")
      .option("--e0", e0, "switch threshold: classic law below [px]")
      .option("--e1", e1, "switch threshold: large projection above [px]")
      .option("--sigma", sigma_text,
              "the secondary task of the third run, a camera twist vx,vy,vz,wx,wy,wz [m/s, rad/s]")
      .option("--out", out_dir, "output folder for sim.png and sim.csv");
  if (auto rc = args.parse(argc, argv)) return *rc;
  if (!(distance > 0.05) || !(duration > 0) || !(rate >= 1) || !(rate <= 1e5)) {
    std::fprintf(stderr, "ildvs sim: --distance must be > 0.05 m, --duration > 0, --rate in [1, 1e5]\n");
    return 2;
  }
  Twist sigma;
  try {
    sigma = parse_twist(sigma_text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs sim: %s\n", e.what());
    return 2;
  }

  sim::PointServoConfig cfg;
  cfg.scheme.camera = {600.0, 600.0, 320.0, 240.0, 640, 480};
  cfg.scheme.depth = DepthPolicy::from_object_size(0.10);
  cfg.scheme.law.lambda = lambda;
  cfg.scheme.law.e0_px = e0;
  cfg.scheme.law.e1_px = e1;
  if (!is_valid(cfg.scheme.law)) {
    std::fprintf(stderr, "ildvs sim: need lambda > 0 and 0 <= e0 < e1\n");
    return 2;
  }
  cfg.rate_hz = rate;
  cfg.duration_s = duration;
  cfg.goal_world_T_cam.position = Eigen::Vector3d(0, 0, -distance);
  const Pose offset{Eigen::Vector3d(dx, dy, dz), from_rotation_vector(Eigen::Vector3d(0, 0, deg(yaw))) *
                                                     from_rotation_vector(Eigen::Vector3d(0, deg(pitch), 0)) *
                                                     from_rotation_vector(Eigen::Vector3d(deg(roll), 0, 0))};
  cfg.start_world_T_cam = compose(cfg.goal_world_T_cam, offset);

  std::vector<Case> cases{{"classic IBVS", PrimaryLaw::classic, Scheme::dvs, false, {}},
                          {"large projection", PrimaryLaw::switched, Scheme::dvs, false, {}},
                          {"large projection + sigma", PrimaryLaw::switched, Scheme::ildvs, true, {}}};
  for (auto& c : cases) {
    cfg.scheme.law.primary = c.law;
    cfg.scheme.scheme = c.scheme;
    cfg.scheme.split = SigmaSplit::full;
    // σ is given as a camera twist; the scheme takes it as an end-effector base twist (camera = end
    // effector).
    sim::SigmaFunction f;
    if (c.with_sigma) f = [&](double, const Pose& p) { return ee_to_base(sigma, p.orientation); };
    c.result = sim::simulate_point_servo(cfg, f);
  }

  CornerFeatures desired;
  sim::project_scene(cfg.scene, cfg.scheme.camera, cfg.goal_world_T_cam, desired);
  std::printf("start: %.0f cm and %.1f deg from the goal; %g s at %g Hz, lambda %g, e0/e1 %g/%g px\n",
              100 * offset.position.norm(),
              angle_between_deg(offset.orientation, Eigen::Quaterniond::Identity()), duration, rate, lambda,
              e0, e1);
  std::printf("%-26s %10s %10s %12s %12s %s\n", "run", "eta0[px]", "eta[px]", "t(<1px)[s]", "pose err[mm]",
              "status");
  for (const auto& c : cases) {
    const auto& r = c.result;
    const double pos_err =
        r.trace.empty() ? NAN
                        : 1000 * (r.trace.back().world_T_cam.position - cfg.goal_world_T_cam.position).norm();
    std::printf("%-26s %10.1f %10.4f %12.3f %12.2f %s\n", c.name.c_str(),
                r.trace.empty() ? NAN : r.trace[0].eta, r.final_eta, time_below(r, 1.0), pos_err,
                std::string(to_string(r.status)).c_str());
  }
  std::filesystem::create_directories(out_dir);
  write_csv(out_dir + "/sim.csv", cases);
  write_png(out_dir + "/sim.png", cases, desired, cfg.scheme.law);
  std::printf("wrote %s/sim.png and %s/sim.csv\n", out_dir.c_str(), out_dir.c_str());
  for (const auto& c : cases) {
    if (c.result.status != Status::ok) return 1;
  }
  return 0;
}

}  // namespace ildvs::tools
