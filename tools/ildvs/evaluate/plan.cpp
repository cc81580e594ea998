#include "plan.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/frames.hpp"
#include "run_metrics.hpp"
#include "sim/scene.hpp"

namespace ildvs::tools::evaluate {
namespace {

namespace fs = std::filesystem;

// The point the camera is aimed at: the object's centre, half its height above its footprint.
Eigen::Vector3d object_centre(const sim::SimWorld& world, const Pose& base_T_object) {
  return base_T_object.position + Eigen::Vector3d(0.0, 0.0, 0.5 * world.scene.object.size_m.z());
}

std::string world_path(const PlanOptions& o, std::size_t position_index) {
  return o.out_dir + "/worlds/" + o.task + "_p" + std::to_string(position_index) + ".yaml";
}

}  // namespace

TaskSetup load_task(const PlanOptions& o) {
  TaskSetup t;
  t.task = o.task;
  t.demos = node_train::load_demo_csv(o.source_dir + "/data/demos/" + o.task + "_train.csv");
  t.world_file = fs::absolute(o.source_dir + "/config/sim/" + o.task + ".yaml").lexically_normal().string();
  t.world = sim::load_sim_world(t.world_file);
  const auto& cam = t.world.camera.intrinsics;
  t.goal_demo = demo::make_demo_task(t.demos, o.config.goal_demo, cam.width, cam.height);
  if (o.config.goal_box == "rendered") {
    const auto box = demo::rendered_goal_box(t.goal_demo, t.world);
    if (!box)
      throw std::runtime_error(t.world_file + ": the object is not in view from demonstration " +
                               std::to_string(o.config.goal_demo) + "'s final pose");
    t.goal_demo.desired_box_px = *box;
  }
  t.model_file = o.model_file;
  // The cup task is scored by the drop: the opening comes from the world the cup was fitted into, the object
  // and the tool from config/evaluate.yaml.
  const auto opening = sim::cup_opening(t.world.scene);
  t.scores_drops = opening.has_value();
  if (opening) {
    t.drop.cup_inner_radius_m = opening->radius_m;
    t.drop.rim_width_m = opening->rim_width_m;
    t.drop.cup_height_m = opening->centre_m.z() - t.world.scene.table.height_m;
  }
  t.drop.object_radius_m = o.config.object_radius_m;
  t.drop.tool_offset_m = o.config.tool_offset_m;
  if (t.scores_drops && !eval::is_valid(t.drop))
    throw std::runtime_error(o.config.file + ": drop: the object (radius " +
                             std::to_string(t.drop.object_radius_m) +
                             " m) does not fit the cup's opening (inner radius " +
                             std::to_string(t.drop.cup_inner_radius_m) + " m)");
  return t;
}

std::vector<RunSpec> make_plan(const TaskSetup& setup, const PlanOptions& o) {
  fs::create_directories(o.out_dir + "/worlds");
  const Pose trained_object = sim::base_T_object(setup.world.scene);
  const auto& cam = setup.world.camera;
  std::vector<RunSpec> runs;
  // Starts and seeds first, per position and trial: every scheme gets the same ones.
  struct Trial {
    std::uint64_t seed;
    int demo;
    Pose start;
  };
  std::vector<std::vector<Trial>> trials(o.positions.size());
  for (std::size_t p = 0; p < o.positions.size(); ++p) {
    const Pose object = eval::offset_object(trained_object, o.positions[p]);
    const sim::SimWorld moved = world_for(setup, object);
    std::ofstream(world_path(o, p)) << sim::sim_world_yaml(
        moved, "Simulated world of " + setup.world_file + " with the object at " + o.positions[p].label);
    for (int k = 0; k < o.trials; ++k) {
      const std::uint64_t seed = eval::trial_seed(o.seed, o.task, p, k);
      const int demo = k % static_cast<int>(setup.demos.demos.size());
      const Pose demo_start = setup.goal_demo.paths[static_cast<std::size_t>(demo)].front();
      const Pose aimed =
          o.config.start_rule == "carry"
              ? compose(compose(object, inverse(trained_object)), demo_start)
              : eval::aimed_start(demo_start, cam.ee_T_cam, object_centre(setup.world, trained_object),
                                  object_centre(setup.world, object));
      Rng rng(seed);
      const Pose start = eval::perturb_start(aimed, o.config.perturbation, rng);
      if (!sim::visible_box(moved.scene, cam.intrinsics, compose(start, cam.ee_T_cam))) {
        throw std::runtime_error(
            "position " + o.positions[p].label + ", trial " + std::to_string(k) +
            ": the object is not in view from the start (behind the camera or outside the "
            "image): this layout cannot be evaluated from demonstration " +
            std::to_string(demo) + "'s start");
      }
      trials[p].push_back({seed, demo, start});
    }
  }
  for (const auto& scheme : o.schemes) {
    for (std::size_t p = 0; p < o.positions.size(); ++p) {
      for (int k = 0; k < o.trials; ++k) {
        RunSpec s;
        s.index = runs.size();
        s.task = o.task;
        s.scheme = scheme;
        s.position_index = p;
        s.position = o.positions[p];
        s.trial = k;
        s.seed = trials[p][static_cast<std::size_t>(k)].seed;
        s.start_demo = trials[p][static_cast<std::size_t>(k)].demo;
        s.start = trials[p][static_cast<std::size_t>(k)].start;
        s.base_T_object = eval::offset_object(trained_object, o.positions[p]);
        s.run_dir = o.out_dir + "/runs/" + scheme + "/p" + std::to_string(p) + "_t" + std::to_string(k);
        s.horizon_s = o.horizon_s;
        runs.push_back(s);
      }
    }
  }
  return runs;
}

void write_run_files(RunSpec& s, const TaskSetup& setup, const PlanOptions& o, const std::string& bus,
                     int udp_local_port, int udp_peer_port) {
  fs::create_directories(s.run_dir);
  DemoConfigInputs in =
      demo_config_inputs(s.run_dir, o.source_dir, o.dds_settings, o.domain, world_path(o, s.position_index),
                         world_for(setup, s.base_T_object), setup.goal_demo, o.task, s.scheme, o.sigma_split);
  in.depth = o.depth;
  in.interaction = o.interaction;
  in.model_file = s.scheme == "dvs" ? "" : setup.model_file;
  in.start = s.start;
  in.bus_backend = bus;
  in.udp_local_port = udp_local_port;
  in.udp_peer_port = udp_peer_port;
  in.bus_feedback_timeout_s = o.config.hil_feedback_timeout_s;
  in.faults = o.config.faults;
  in.faults.seed = s.seed;
  in.annotate = false;
  // Room for the novel positions: the demonstrations' box grown by the largest object offset too.
  double reach = 0.0;
  for (const auto& p : o.positions)
    reach = std::max({reach, std::abs(p.dx_m), std::abs(p.dy_m)});
  in.workspace_margin_m = 0.15 + reach;
  s.files = write_demo_configs(in);
}

}  // namespace ildvs::tools::evaluate
