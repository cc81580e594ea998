#include "inprocess_run.hpp"

#include <deque>

#include "bus/loopback_robot.hpp"
#include "control/node_sigma.hpp"
#include "control_loop.hpp"
#include "controld_config.hpp"
#include "core/box_features.hpp"
#include "core/frames.hpp"
#include "detector.hpp"
#include "perception_config.hpp"
#include "perception_loop.hpp"
#include "run_metrics.hpp"
#include "sim/render.hpp"
#include "wire/features_wire.hpp"

namespace ildvs::tools::evaluate {
namespace {

using control::State;

// The simulated clock every piece of one run reads; one per worker thread.
thread_local std::int64_t g_now_ns = 0;
std::int64_t sim_now() noexcept {
  return g_now_ns;
}

// The sim camera on the simulated clock: renders the world from the pose it is aimed at, stamped now.
class RenderedCamera final : public perception::FrameSource {
 public:
  explicit RenderedCamera(const sim::SimWorld& world) : world_(world) {}
  void aim(const Pose& base_T_ee) { base_T_ee_ = base_T_ee; }

  perception::ReadResult read(perception::Frame& f) override {
    f.index = index_++;
    f.origin = "sim";
    f.stamp_ns = g_now_ns;
    f.capture_mono_ns = g_now_ns;
    sim::render(world_.scene, world_.camera.intrinsics, compose(base_T_ee_, world_.camera.ee_T_cam), image_);
    f.image = image_;
    return {perception::ReadStatus::frame, {}};
  }
  std::string describe() const override { return "in-process sim camera"; }

 private:
  const sim::SimWorld& world_;
  Pose base_T_ee_;
  cv::Mat image_;
  std::uint64_t index_ = 0;
};

class LastSample final : public perception::FeatureSink {
 public:
  void publish(const perception::FrameReport& r) override { last = r.features; }
  std::string describe() const override { return "in-process"; }
  FeatureSample last;
};

controld::CommandSlot command_slot(command::Command c, command::Verb verb, std::uint64_t id) {
  controld::CommandSlot slot;
  slot.request_id = id;
  slot.seq = id;
  slot.valid = true;
  slot.verb = verb;
  slot.command = c;
  slot.sender.append("ildvs evaluate");  // the one operator of the run (docs/design.md §5.5)
  return slot;
}

}  // namespace

RunResult run_in_process(const RunSpec& spec, const TaskSetup& setup, const InProcessOptions& options) {
  RunResult r;
  r.spec = spec;
  const controld::ControldConfig cc = controld::load_config(spec.files.controld);
  const perception::PerceptionConfig pc = perception::load_perception_config(spec.files.perception);
  const sim::SimWorld& world = pc.source.sim.world;
  const sim::SimWorld truth = world_for(setup, spec.base_T_object);

  g_now_ns = 1'000'000'000;
  const auto period_ns = static_cast<std::int64_t>(1e9 / cc.control.rate_hz);
  const auto frame_ns = static_cast<std::int64_t>(1e9 / options.camera_fps);
  const auto latency_ns = static_cast<std::int64_t>(options.perception_latency_s * 1e9);

  bus::LoopbackRobot robot(cc.bus.loopback, &sim_now);
  std::unique_ptr<control::NodeSigma> sigma;
  if (cc.model) sigma = std::make_unique<control::NodeSigma>(*cc.model, cc.node);
  auto channels = std::make_unique<controld::Channels>();
  controld::ControlLoop loop(cc.control, sigma.get(), robot, *channels,
                             static_cast<std::uint32_t>(cc.control.rate_hz / cc.status_rate_hz));
  channels->perception_alive.store(true);

  auto detector = perception::make_detector(pc.detector);
  RenderedCamera camera(world);
  LastSample sink;
  perception::PerceptionLoop perception(pc, camera, *detector, sink, nullptr);

  struct InFlight {
    std::int64_t due_ns;
    msg::Features sample;
  };
  std::deque<InFlight> in_flight;
  std::uint64_t last_accepted = 0;
  std::int64_t next_frame_ns = g_now_ns;
  std::int64_t started_ns = 0;
  std::int64_t next_trace_ns = 0;
  const std::int64_t arm_at_ns = g_now_ns + 200'000'000;
  const std::int64_t start_earliest_ns = g_now_ns + 1'000'000'000;
  const std::int64_t give_up_ns = g_now_ns + 10'000'000'000;  // no start in 10 s: the run failed
  bool armed = false;
  std::int64_t start_sent_ns = 0;
  std::uint64_t command_id = 1;
  const CornerFeatures desired = corner_features(setup.goal_demo.desired_box_px);

  for (;; g_now_ns += period_ns) {
    if (g_now_ns >= next_frame_ns) {
      next_frame_ns += frame_ns;
      camera.aim(robot.measured());
      perception.step();
      in_flight.push_back({g_now_ns + latency_ns, wire::features_to_wire(sink.last)});
      if (started_ns != 0) {
        ++r.frames;
        if (!sink.last.valid) ++r.frames_without_features;
      }
    }
    while (!in_flight.empty() && in_flight.front().due_ns <= g_now_ns) {
      // What the daemon's DDS thread does with every sample: convert, screen, hand over the newest accepted.
      const FeatureSample s = wire::features_from_wire(in_flight.front().sample, g_now_ns);
      in_flight.pop_front();
      const control::Verdict v = control::screen_features(s, g_now_ns, last_accepted, cc.features);
      if (!control::hands_over(v)) continue;
      last_accepted = s.seq;
      controld::FeatureSlot& slot = channels->features.back();
      slot.present = true;
      slot.sample = s;
      channels->features.publish();
    }
    const control::Controller& c = loop.controller();
    if (!armed && g_now_ns >= arm_at_ns) {
      channels->commands.try_push(command_slot(command::Arm{}, command::Verb::arm, 1));
      armed = true;
    }
    if (started_ns == 0 && c.state() == State::armed && g_now_ns >= start_earliest_ns &&
        g_now_ns - start_sent_ns >= 100'000'000 && c.status().feature_age_s >= 0.0 &&
        c.status().feature_age_s < cc.control.feature_timeout_s) {
      channels->commands.try_push(command_slot(command::Start{}, command::Verb::start, ++command_id));
      start_sent_ns = g_now_ns;
    }
    loop.cycle({g_now_ns, g_now_ns, 0, false});
    // Started once the start command took the controller out of `armed` (into servoing, or straight into a
    // hold: an IIL start outside the NODE's envelope).
    if (started_ns == 0 && start_sent_ns != 0 && c.state() != State::armed && c.state() != State::fault) {
      started_ns = g_now_ns;
      next_trace_ns = g_now_ns;
    }
    if (started_ns == 0) {
      if (g_now_ns > give_up_ns || c.state() == State::fault) {
        r.failure = c.state() == State::fault
                        ? "fault before the start: " + std::string(c.status().fault_reason.view())
                        : "the controller did not start within 10 s (" +
                              std::string(control::to_string(c.state())) + ")";
        r.final_pose = robot.measured();
        return r;
      }
      continue;
    }
    if (g_now_ns >= next_trace_ns) {
      next_trace_ns += 10'000'000;
      const auto& st = c.status();
      TraceSample t;
      t.t_s = static_cast<double>(g_now_ns - started_ns) * 1e-9;
      t.measured = robot.measured();
      t.eta_px = st.eta_px;
      t.feature_age_s = st.feature_age_s;
      t.features_valid = st.features_valid;
      t.eta_seen_px = seen_eta_px(truth, t.measured, desired);
      t.state = st.state;
      t.alpha = st.alpha;
      t.sigma_weight = st.sigma_weight;
      r.trace.push_back(t);
      if (st.state == State::converged && r.converged_at_s < 0.0) r.converged_at_s = t.t_s;
    }
    if (g_now_ns - started_ns >= static_cast<std::int64_t>(spec.horizon_s * 1e9)) break;
  }
  const auto& st = loop.controller().status();
  r.completed = true;
  r.final_pose = robot.measured();
  r.gate_interventions = st.gate_interventions;
  r.fault_bits = st.fault_bits;
  r.end_state = std::string(control::to_string(st.state));
  r.feature_timeout_s = cc.control.feature_timeout_s;
  compute_metrics(setup, r, cc.control.converge_eta_px);
  return r;
}

}  // namespace ildvs::tools::evaluate
