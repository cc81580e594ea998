#include "hil_run.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bus/free_udp_ports.hpp"
#include "control/state.hpp"
#include "core/box_features.hpp"
#include "dds/wire_pose.hpp"
#include "run_metrics.hpp"
#include "runs/live_run.hpp"
#include "wire/status_codes.hpp"

namespace ildvs::tools::evaluate {
namespace {

Pose measured(const msg::Status& s) {
  Pose p = dds::pose_from_wire(s.pose_measured);
  p.orientation.normalize();
  return p;
}

}  // namespace

RunResult run_hil(RunSpec spec, const TaskSetup& setup, const PlanOptions& options,
                  const HilPrograms& programs) {
  RunResult r;
  const auto [controller_port, robot_port] = bus::free_loopback_udp_ports();
  write_run_files(spec, setup, options, "udp", controller_port, robot_port);
  r.spec = spec;
  std::ostringstream start;
  start.precision(12);
  const auto& p = spec.start.position;
  const auto& q = spec.start.orientation;
  start << p.x() << ',' << p.y() << ',' << p.z() << ',' << q.w() << ',' << q.x() << ',' << q.y() << ','
        << q.z();

  LiveRunConfig live;
  live.files = spec.files;
  live.out_dir = spec.run_dir;
  live.controld = programs.controld;
  live.perception = programs.perception;
  live.simrobot = programs.simrobot;
  live.simrobot_args = {"--config", spec.files.controld, "--initial-pose", start.str(), "--priority", "70"};
  live.duration_s = spec.horizon_s;
  live.stop_when_converged = false;
  const LiveRunResult run = run_live(live);
  if (!run.started) {
    r.failure = run.error;
    return r;
  }
  const sim::SimWorld truth = world_for(setup, spec.base_T_object);
  const CornerFeatures desired = corner_features(setup.goal_demo.desired_box_px);
  for (const auto& received : run.history) {
    const msg::Status& s = received.status;
    TraceSample t;
    t.t_s = static_cast<double>(s.stamp_ns - run.start_stamp_ns) * 1e-9;
    if (t.t_s > spec.horizon_s + 1e-9) break;
    t.measured = measured(s);
    t.eta_px = s.eta_px;
    t.feature_age_s = s.feature_age_s;
    t.features_valid = s.features_valid;
    t.eta_seen_px = seen_eta_px(truth, t.measured, desired);
    const std::optional<control::State> state = wire::state_from_wire(s.state);
    if (!state) {
      r.failure = "status seq " + std::to_string(s.seq) + " has " + wire::state_name_from_wire(s.state);
      return r;
    }
    t.state = *state;
    t.alpha = s.alpha;
    t.sigma_weight = s.node_weight;
    r.trace.push_back(t);
    if (s.state == ildvs_msgs_msg_Status_Constants_STATE_CONVERGED && r.converged_at_s < 0.0)
      r.converged_at_s = t.t_s;
  }
  if (r.trace.empty()) {
    r.failure = "no status while servoing";
    return r;
  }
  const msg::Status& last = run.history.back().status;
  r.completed = run.outcome == "duration";
  if (!r.completed) r.failure = run.outcome;
  r.final_pose = r.trace.back().measured;
  r.gate_interventions = last.gate_interventions;
  r.fault_bits = last.fault_bits;
  r.end_state = wire::state_name_from_wire(last.state);
  r.feature_timeout_s = spec.files.features_timeout_s;
  r.frames = run.features.seen;
  r.frames_without_features = run.features.invalid;
  compute_metrics(setup, r, spec.files.converge_eta_px);
  return r;
}

}  // namespace ildvs::tools::evaluate
