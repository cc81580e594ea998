// `ildvs fit-scene`: the simulated worlds of demonstration tasks. Fits each task's object (place, size,
// shape) and one camera mounting on the end effector (hand-eye) shared by all the tasks given, so that each
// object's silhouette box, seen from every demonstrated pose, matches the box the detector recorded
// (sim/scene_fit.hpp), and writes one world file per task for the `sim` frame source
// (config/sim/<task>.yaml) with the exact command, the fitted numbers and the residuals in its header.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "cli/args.hpp"
#include "config/camera_section.hpp"
#include "core/frames.hpp"
#include "demo/demo_task.hpp"
#include "sim/fit_report.hpp"
#include "sim/scene_file.hpp"
#include "sim/scene_fit.hpp"
#include "subcommands.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;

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

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    out.push_back(item);
  return out;
}

// One value per demonstration file from a comma list: one value for all, or exactly one per file.
std::vector<std::string> per_file(const std::string& text, std::size_t files, const char* option) {
  std::vector<std::string> v = split(text);
  if (v.size() == 1) v.assign(files, v[0]);
  if (v.size() != files)
    throw std::invalid_argument(std::string(option) + ": give one value or one per demonstration file (" +
                                std::to_string(files) + "), comma separated");
  return v;
}

// "data/demos/cup_train.csv" -> "cup".
std::string task_name(const std::string& path) {
  std::string stem = fs::path(path).stem().string();
  if (const auto cut = stem.find('_'); cut != std::string::npos && cut > 0) stem.resize(cut);
  return stem;
}

std::string fmt(const char* format, auto... values) {
  char text[512];
  std::snprintf(text, sizeof text, format, values...);
  return text;
}

std::string describe_object(const sim::SceneObject& o) {
  switch (o.shape) {
    case sim::ObjectShape::box:
      return fmt("box %.1f x %.1f x %.1f mm (height fixed), at %.1f, %.1f mm, yaw %.1f deg",
                 o.size_m.x() * 1e3, o.size_m.y() * 1e3, o.size_m.z() * 1e3, o.position_m.x() * 1e3,
                 o.position_m.y() * 1e3, o.yaw_rad * 180 / std::numbers::pi);
    case sim::ObjectShape::cylinder:
      return fmt("cylinder diameter %.1f mm, height %.1f mm (fixed), at %.1f, %.1f mm", o.size_m.x() * 1e3,
                 o.size_m.z() * 1e3, o.position_m.x() * 1e3, o.position_m.y() * 1e3);
    case sim::ObjectShape::cup: {
      std::string s = fmt("cup: rim diameter %.1f mm, bottom %.1f mm, height %.1f mm, at %.1f, %.1f mm",
                          o.size_m.x() * 1e3, o.cup.bottom_diameter_m * 1e3, o.size_m.z() * 1e3,
                          o.position_m.x() * 1e3, o.position_m.y() * 1e3);
      if (o.cup.handle) {
        const auto& k = *o.cup.handle;
        s += fmt("; handle towards %.1f deg, %.1f-%.1f mm above the table, reaching %.1f mm",
                 o.yaw_rad * 180 / std::numbers::pi, k.bottom_m * 1e3, k.top_m * 1e3, k.reach_m * 1e3);
      }
      return s;
    }
  }
  return "";
}

std::string fixed_priors(const sim::SceneObject& o) {
  switch (o.shape) {
    case sim::ObjectShape::box:
    case sim::ObjectShape::cylinder:
      return fmt("object height %.3f m", o.size_m.z());
    case sim::ObjectShape::cup: {
      std::string s = fmt("rim width %.1f mm, floor %.1f mm", o.cup.rim_width_m * 1e3, o.cup.floor_m * 1e3);
      if (o.cup.handle) s += fmt(", handle thickness %.1f mm", o.cup.handle->thickness_m * 1e3);
      return s;
    }
  }
  return "";
}

}  // namespace

int fit_scene_main(int argc, char** argv) {
  std::vector<std::string> demo_paths;
  std::string output, out_dir, intrinsics_from = std::string(ILDVS_SOURCE_DIR) + "/config/controld.yaml";
  std::string shapes, object_heights = "0.04", colour = "40,40,200", table_mode = "auto";
  double table_height = 0.0, table_size = 1.2, rim_width = 0.004, floor = 0.008, handle_thickness = 0.012;
  bool no_handle = false, equal_weights = false;
  int stride = 5, yaw_starts = 8, pose_lag = 0;
  std::string residuals_csv;
  cli::ArgParser args(
      "ildvs fit-scene",
      "Fit the simulated worlds of one or more demonstration tasks (each task's object, one hand-eye for the "
      "one camera on the robot, the table) to the boxes recorded along the demonstrations, and write one "
      "world file per task for the sim frame source.");
  args.rest("DEMOS", demo_paths, "demonstration CSVs (data/demos/<task>_train.csv), one per task", 1)
      .option("-o", output, "world file to write (one demonstration file only)")
      .option("--out-dir", out_dir,
              "write <DIR>/<task>.yaml per demonstration file (<task>: its name up to '_')")
      .option("--shape", shapes,
              "object shape per file, box|cylinder|cup, comma separated (default: cup for a task named cup, "
              "box otherwise)")
      .option(
          "--object-height", object_heights,
          "box or cylinder height in m per file, or one for all (a prior: boxes from above barely see it)")
      .choice(
          "--table", table_mode, {"auto", "fixed", "shared", "per-task"},
          "table height: fixed at --table-height, one fitted for all tasks, or one fitted per task; auto: "
          "shared for several files, fixed for one")
      .option("--table-height", table_height,
              "table plane z in the robot base frame, m (fixed, or the start)")
      .option("--table-size", table_size, "side of the square table around each object, m")
      .option("--rim-width", rim_width, "a cup's wall thickness at the rim, m (a prior: boxes cannot see it)")
      .option("--floor", floor, "a cup's inner floor above the table, m (a prior)")
      .option("--handle-thickness", handle_thickness, "a cup handle's thickness, m (a prior)")
      .flag("--no-handle", no_handle, "a cup without a handle")
      .flag("--equal-weights", equal_weights,
            "every box coordinate of every task counts the same (default: each task weighted by 1/its rms)")
      .option("--stride", stride, "use every n-th sample of each demonstration (and its last)")
      .option(
          "--pose-lag", pose_lag,
          "pair each box with the pose this many samples earlier (negative: later), to test a time offset")
      .option("--residuals-csv", residuals_csv, "write every view's recorded and fitted box to this CSV")
      .option("--yaw-starts", yaw_starts,
              "hand-eye rotations about the flange axis and handle directions tried")
      .option("--intrinsics-from", intrinsics_from,
              "a YAML file whose camera: section gives the intrinsics (its hand-eye is ignored)")
      .option("--colour", colour,
              "object colour B,G,R (the default red matches the colour detector's default)")
      .epilog(
          "Every task given shares the one hand-eye (one robot, one camera). The intrinsics and what boxes "
          "cannot see (a box's height; a cup's wall, floor and handle thickness) are fixed; everything else "
          "is "
          "fitted by Levenberg-Marquardt from --yaw-starts hand-eye rotations about the flange axis. "
          "Example: ildvs fit-scene data/demos/mouse_train.csv data/demos/cup_train.csv --out-dir "
          "config/sim. "
          "Exit codes: 0 written, 2 bad arguments or input.");
  if (auto code = args.parse(argc, argv)) return *code;
  const std::size_t files = demo_paths.size();
  if (output.empty() == out_dir.empty() || (!output.empty() && files != 1)) {
    std::fprintf(stderr, "ildvs fit-scene: give -o FILE (one demonstration file) or --out-dir DIR\n%s",
                 args.usage().c_str());
    return 2;
  }
  if (!(table_size > 0.0) || stride < 1 || yaw_starts < 1) {
    std::fprintf(stderr,
                 "ildvs fit-scene: --table-size must be positive, --stride and --yaw-starts at least 1\n");
    return 2;
  }

  std::vector<sim::FitTask> tasks(files);
  sim::Bgr object_colour;
  CameraIntrinsics camera;
  try {
    object_colour = parse_bgr(colour, "--colour");
    camera = config::read_camera_section(config::Node::load_file(intrinsics_from).child("camera")).intrinsics;
    std::vector<std::string> shape_list(files);
    if (!shapes.empty()) shape_list = per_file(shapes, files, "--shape");
    const std::vector<std::string> heights = per_file(object_heights, files, "--object-height");
    for (std::size_t i = 0; i < files; ++i) {
      sim::FitTask& t = tasks[i];
      t.name = task_name(demo_paths[i]);
      for (std::size_t j = 0; j < i; ++j) {
        if (tasks[j].name == t.name)
          throw std::invalid_argument("two demonstration files for task '" + t.name + "'");
      }
      std::string shape = shape_list[i].empty() ? (t.name == "cup" ? "cup" : "box") : shape_list[i];
      if (shape != "box" && shape != "cylinder" && shape != "cup")
        throw std::invalid_argument("--shape: '" + shape + "' is not box, cylinder or cup");
      sim::SceneObject& p = t.prior;
      p.colour = object_colour;
      if (shape == "cup") {
        p.shape = sim::ObjectShape::cup;
        p.size_m = Eigen::Vector3d(0.08, 0.08, 0.09);  // starting values, fitted
        p.cup.bottom_diameter_m = 0.08;
        p.cup.rim_width_m = rim_width;
        p.cup.floor_m = floor;
        if (!no_handle) {
          p.cup.handle.emplace();
          p.cup.handle->thickness_m = handle_thickness;
        }
        if (const auto problem = sim::cup_shape_problem(p))
          throw std::invalid_argument("cup prior: " + problem->key + " " + problem->problem);
      } else {
        p.shape = shape == "box" ? sim::ObjectShape::box : sim::ObjectShape::cylinder;
        char* end = nullptr;
        const double h = std::strtod(heights[i].c_str(), &end);
        if (end == heights[i].c_str() || *end != '\0')
          throw std::invalid_argument("--object-height: '" + heights[i] + "' is not a number");
        if (!(h > 0.0 && h < 2.0)) throw std::invalid_argument("--object-height must be in (0, 2) m");
        p.size_m.z() = h;
      }
      const node_train::DemoSet demos = node_train::load_demo_csv(demo_paths[i]);
      t.views = demo::view_samples(demos, camera.width, camera.height, stride, pose_lag);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs fit-scene: %s\n", e.what());
    return 2;
  }

  sim::SceneFitOptions o;
  o.camera = camera;
  if (table_mode == "auto") table_mode = files > 1 ? "shared" : "fixed";
  o.table = table_mode == "fixed"    ? sim::TableFit::fixed
            : table_mode == "shared" ? sim::TableFit::shared
                                     : sim::TableFit::per_task;
  o.table_height_m = table_height;
  o.yaw_starts = yaw_starts;
  o.weigh_tasks = !equal_weights;
  std::size_t total_views = 0;
  for (const auto& t : tasks)
    total_views += t.views.size();
  std::fprintf(stderr, "ildvs fit-scene: fitting %zu views of %zu task(s) ...\n", total_views, files);
  const auto started = std::chrono::steady_clock::now();
  const sim::SceneFitResult fit = sim::fit_scene(tasks, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::fprintf(stderr, "ildvs fit-scene: fitted in %.0f s\n",
               seconds);  // not in the files: they stay reproducible

  // What every world file says about the joint fit.
  std::ostringstream command;
  command << "ildvs fit-scene";
  for (int i = 1; i < argc; ++i)
    command << ' ' << argv[i];
  const Eigen::AngleAxisd he(fit.ee_T_cam.orientation);
  std::string common =
      fmt("Hand-eye ee_T_cam (fitted): %.1f deg about [%.3f, %.3f, %.3f], offset %.1f, %.1f, %.1f mm",
          he.angle() * 180 / std::numbers::pi, he.axis().x(), he.axis().y(), he.axis().z(),
          fit.ee_T_cam.position.x() * 1e3, fit.ee_T_cam.position.y() * 1e3, fit.ee_T_cam.position.z() * 1e3);
  if (files > 1) {
    common += ", shared by the tasks";
    for (std::size_t i = 0; i < files; ++i)
      common += fmt(" %s (weight %.3f)", tasks[i].name.c_str(), fit.tasks[i].weight);
  }
  common += fmt(";\nall %zu views of %zu task(s): rms %.2f px, worst %.1f px.\n", total_views, files,
                fit.rms_px, fit.max_px);
  common +=
      fmt("Fixed priors: the intrinsics (from %s)", fs::path(intrinsics_from).filename().string().c_str());
  common += o.table == sim::TableFit::fixed ? fmt(", table z = %.3f m", table_height) : std::string();
  common += ".\nFitted, with standard errors from the residuals' spread:\n";
  for (const auto& p : fit.parameters)
    common += fmt("  %s %.4f +- %.4f\n", p.name.c_str(), p.value, p.standard_error);

  for (std::size_t i = 0; i < files; ++i) {
    const sim::TaskFit& r = fit.tasks[i];
    sim::SimWorld world;
    world.camera = {camera, fit.ee_T_cam};
    world.scene.object = r.object;
    world.scene.table.height_m = r.table_height_m;
    world.scene.table.centre_m = r.object.position_m;
    world.scene.table.size_m = Eigen::Vector2d(table_size, table_size);
    std::ostringstream header;
    header << "Simulated world for " << fs::path(demo_paths[i]).filename().string()
           << " (the sim frame source of ildvs-perception renders it).\n";
    header << "Written by: " << command.str() << "\n" << common;
    header << "Object (fitted): " << describe_object(r.object) << fmt("; table z = %.4f m", r.table_height_m)
           << (o.table == sim::TableFit::fixed ? " (fixed)" : "") << ".\n";
    header << "Object priors (fixed): " << fixed_priors(r.object) << ".\n";
    if (const auto opening = sim::cup_opening(world.scene)) {
      header << fmt("Opening (object.opening): centre %.4f, %.4f, %.4f m, inner radius %.4f m, rim %.4f m.\n",
                    opening->centre_m.x(), opening->centre_m.y(), opening->centre_m.z(), opening->radius_m,
                    opening->rim_width_m);
    }
    header << fmt("Box residuals over %zu views (every %d-th sample): rms %.2f px, worst %.1f px.\n",
                  tasks[i].views.size(), stride, r.rms_px, r.max_px);
    header << sim::format_residuals(
        sim::residuals_by_demo(world.scene, camera, fit.ee_T_cam, tasks[i].views));
    const std::string path =
        output.empty() ? (fs::path(out_dir) / (tasks[i].name + ".yaml")).string() : output;
    std::error_code ec;
    if (const auto dir = fs::path(path).parent_path(); !dir.empty()) fs::create_directories(dir, ec);
    std::ofstream out(path);
    if (!out || !(out << sim::sim_world_yaml(world, header.str()))) {
      std::fprintf(stderr, "ildvs fit-scene: cannot write '%s'\n", path.c_str());
      return 1;
    }
    std::fputs(header.str().c_str(), stdout);
    std::printf("wrote %s\n\n", path.c_str());
  }
  if (!residuals_csv.empty()) {
    std::ofstream csv(residuals_csv);
    csv << "task,demo,step,rec_umin,rec_vmin,rec_umax,rec_vmax,fit_umin,fit_vmin,fit_umax,fit_vmax\n";
    for (std::size_t i = 0; i < files; ++i) {
      sim::Scene scene;
      scene.object = fit.tasks[i].object;
      scene.table.height_m = fit.tasks[i].table_height_m;
      const sim::ObjectSilhouette silhouette(scene);
      for (const auto& v : tasks[i].views) {
        const auto b = silhouette.visible_box(camera, compose(v.base_T_ee, fit.ee_T_cam), 1e-3);
        csv << tasks[i].name << ',' << v.demo << ',' << v.step << ',' << v.box_px.u_min << ','
            << v.box_px.v_min << ',' << v.box_px.u_max << ',' << v.box_px.v_max;
        if (b) csv << ',' << b->u_min << ',' << b->v_min << ',' << b->u_max << ',' << b->v_max;
        csv << "\n";
      }
    }
  }
  return 0;
}

}  // namespace ildvs::tools
