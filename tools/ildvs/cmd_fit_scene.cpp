// `ildvs fit-scene`: the simulated world for a demonstration task. Fits the object's place, size and yaw and
// the camera's mounting on the end effector (hand-eye) so that the object's silhouette box, seen from every
// demonstrated pose, matches the box the detector recorded (sim/scene_fit.hpp), and writes the world file the
// `sim` frame source renders (config/sim/<task>.yaml) with the exact command and the residuals in its header.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "cli/args.hpp"
#include "config/camera_section.hpp"
#include "demo/demo_task.hpp"
#include "sim/scene_file.hpp"
#include "sim/scene_fit.hpp"
#include "subcommands.hpp"

namespace ildvs::tools {
namespace {

sim::Bgr parse_bgr(const std::string& text, const char* option) {
  std::stringstream in(text);
  int v[3];
  char c1 = 0, c2 = 0;
  if (!(in >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',' || !in.eof())
    throw std::invalid_argument(std::string(option) + ": expected B,G,R (three integers 0..255)");
  for (const int x : v) {
    if (x < 0 || x > 255) throw std::invalid_argument(std::string(option) + ": values must be 0..255");
  }
  return {static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]), static_cast<std::uint8_t>(v[2])};
}

// Per-demonstration rms and the worst coordinate, for the file header and the terminal.
std::string residual_report(const sim::SimWorld& world, const std::vector<sim::ViewSample>& views,
                            int demos) {
  std::ostringstream out;
  char line[160];
  for (int d = 0; d < demos; ++d) {
    double sq = 0.0, worst = 0.0, last_worst = 0.0;
    int n = 0;
    const sim::ViewSample* last = nullptr;
    for (const auto& v : views) {
      if (v.demo != d) continue;
      const Eigen::Vector4d r =
          sim::box_residual(world.scene, world.camera.intrinsics, world.camera.ee_T_cam, v);
      sq += r.squaredNorm();
      worst = std::max(worst, r.cwiseAbs().maxCoeff());
      n += 4;
      last = &v;
    }
    if (last) {
      last_worst = sim::box_residual(world.scene, world.camera.intrinsics, world.camera.ee_T_cam, *last)
                       .cwiseAbs()
                       .maxCoeff();
    }
    std::snprintf(line, sizeof line, "demo %d: rms %.2f px, worst %.1f px, final box within %.1f px\n", d,
                  n ? std::sqrt(sq / n) : 0.0, worst, last_worst);
    out << line;
  }
  return out.str();
}

}  // namespace

int fit_scene_main(int argc, char** argv) {
  std::string demos_path, output, intrinsics_from = std::string(ILDVS_SOURCE_DIR) + "/config/controld.yaml";
  std::string shape = "box", colour = "40,40,200";
  double object_height = 0.04, table_height = 0.0, table_size = 1.2;
  int stride = 5;
  cli::ArgParser args(
      "ildvs fit-scene",
      "Fit the simulated world (object place, size, yaw and the camera's hand-eye) to the boxes "
      "recorded along demonstrations, and write it as a world file for the sim frame source.");
  args.positional("DEMOS", demos_path, "demonstration CSV (data/demos/<task>_train.csv)")
      .option("-o", output, "world file to write (e.g. config/sim/mouse.yaml; required)")
      .choice("--shape", shape, {"box", "cylinder"}, "object shape (a mouse: box, a cup: cylinder)")
      .option("--object-height", object_height,
              "object height in m (a prior: boxes from above barely see it)")
      .option("--table-height", table_height, "table plane z in the robot base frame, m")
      .option("--table-size", table_size, "side of the square table around the object, m")
      .option("--stride", stride, "use every n-th sample of each demonstration (and its last)")
      .option("--intrinsics-from", intrinsics_from,
              "a YAML file whose camera: section gives the intrinsics (its hand-eye is ignored)")
      .option("--colour", colour,
              "object colour B,G,R (the default red matches the colour detector's default)")
      .epilog(
          "The intrinsics, the table height and the object height are fixed; everything else is fitted by "
          "Levenberg-Marquardt from 8 hand-eye rotations about the flange axis. Exit codes: 0 written, "
          "2 bad arguments or input.");
  if (auto code = args.parse(argc, argv)) return *code;
  if (output.empty()) {
    std::fprintf(stderr, "ildvs fit-scene: -o FILE is required\n%s", args.usage().c_str());
    return 2;
  }
  if (!(object_height > 0.0 && object_height < 2.0) || !(table_size > 0.0) || stride < 1) {
    std::fprintf(stderr,
                 "ildvs fit-scene: --object-height must be in (0, 2) m, --table-size positive, "
                 "--stride at least 1\n");
    return 2;
  }

  sim::SimWorld world;
  node::DemoSet demos;
  try {
    world.scene.object.colour = parse_bgr(colour, "--colour");
    const config::Node root = config::Node::load_file(intrinsics_from);
    world.camera.intrinsics = config::read_camera_section(root.child("camera")).intrinsics;
    demos = node::load_demo_csv(demos_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs fit-scene: %s\n", e.what());
    return 2;
  }
  const auto& k = world.camera.intrinsics;
  const auto views = demo::view_samples(demos, k.width, k.height, stride);
  sim::SceneFitOptions o;
  o.camera = k;
  o.shape = shape == "box" ? sim::ObjectShape::box : sim::ObjectShape::cylinder;
  o.object_height_m = object_height;
  o.table_height_m = table_height;
  std::fprintf(stderr, "ildvs fit-scene: fitting %zu views of %zu demonstrations ...\n", views.size(),
               demos.demos.size());
  const sim::SceneFitResult fit = sim::fit_scene(views, o);

  const sim::Bgr chosen_colour = world.scene.object.colour;
  world.scene.object = fit.object;
  world.scene.object.colour = chosen_colour;
  world.camera.ee_T_cam = fit.ee_T_cam;
  world.scene.table.height_m = table_height;
  world.scene.table.centre_m = fit.object.position_m;
  world.scene.table.size_m = Eigen::Vector2d(table_size, table_size);

  const Eigen::AngleAxisd he(fit.ee_T_cam.orientation);
  std::ostringstream header;
  char text[256];
  header << "Simulated world for " << std::filesystem::path(demos_path).filename().string()
         << " (the sim frame source of ildvs-perception renders it).\n";
  header << "Written by: ildvs fit-scene";
  for (int i = 1; i < argc; ++i)
    header << ' ' << argv[i];
  header << "\n";
  std::snprintf(
      text, sizeof text,
      "Fitted: object place, size and yaw, and the hand-eye ee_T_cam (%.1f deg about [%.3f, %.3f, %.3f], "
      "offset %.0f, %.0f, %.0f mm);\n",
      he.angle() * 180 / std::numbers::pi, he.axis().x(), he.axis().y(), he.axis().z(),
      fit.ee_T_cam.position.x() * 1e3, fit.ee_T_cam.position.y() * 1e3, fit.ee_T_cam.position.z() * 1e3);
  header << text;
  std::snprintf(
      text, sizeof text, "fixed priors: the intrinsics (from %s), table z = %.3f m, object height %.3f m.\n",
      std::filesystem::path(intrinsics_from).filename().string().c_str(), table_height, object_height);
  header << text;
  std::snprintf(text, sizeof text,
                "Box residuals over %zu views (every %d-th sample): rms %.2f px, worst %.1f px.\n",
                views.size(), stride, fit.rms_px, fit.max_px);
  header << text << residual_report(world, views, static_cast<int>(demos.demos.size()));

  const std::string yaml = sim::sim_world_yaml(world, header.str());
  std::error_code ec;
  if (const auto dir = std::filesystem::path(output).parent_path(); !dir.empty())
    std::filesystem::create_directories(dir, ec);
  std::ofstream out(output);
  if (!out || !(out << yaml)) {
    std::fprintf(stderr, "ildvs fit-scene: cannot write '%s'\n", output.c_str());
    return 1;
  }
  std::fputs(header.str().c_str(), stdout);
  std::printf("wrote %s\n", output.c_str());
  return 0;
}

}  // namespace ildvs::tools
