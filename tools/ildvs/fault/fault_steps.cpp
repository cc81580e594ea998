#include "fault_steps.hpp"

#include <unistd.h>

#include <algorithm>
#include <iterator>
#include <optional>

#include "clock/clock.hpp"
#include "runs/live_run.hpp"
#include "wire/status_codes.hpp"

namespace ildvs::tools::fault {

using namespace std::chrono_literals;

const char* state_name(std::uint8_t s) {
  // control::to_string's names are string literals, so their data() is NUL-terminated.
  const std::optional<control::State> state = wire::state_from_wire(s);
  return state ? control::to_string(*state).data() : "?";
}

RigSpec rig_in(const std::string& dir) {
  RigSpec spec;
  spec.dir = dir;
  return spec;
}

bool moving_state(std::uint8_t s) {
  return s == SERVOING || s == CONVERGED;
}

double ms_since(std::int64_t from_ns, std::int64_t to_ns) {
  return static_cast<double>(to_ns - from_ns) * 1e-6;
}

void watch(DemoOperator& op, std::chrono::milliseconds d) {
  const auto end = std::chrono::steady_clock::now() + d;
  while (std::chrono::steady_clock::now() < end)
    op.pump(20ms);
}

const msg::Status& latest(DemoOperator& op) {
  op.pump(0ms);
  return op.history().back().status;
}

const msg::Status& latest_after(DemoOperator& op, std::chrono::milliseconds d) {
  watch(op, d);
  return latest(op);
}

std::string state_path(const std::vector<ReceivedStatus>& h, std::size_t from) {
  std::string path;
  int last = -1;
  for (std::size_t i = from; i < h.size(); ++i) {
    if (h[i].status.state == last) continue;
    last = h[i].status.state;
    path += (path.empty() ? "" : " -> ") + std::string(state_name(h[i].status.state));
  }
  return path;
}

const msg::Status* first_where(const std::vector<ReceivedStatus>& h, std::size_t from,
                               const std::function<bool(const msg::Status&)>& pred) {
  for (std::size_t i = from; i < h.size(); ++i)
    if (pred(h[i].status)) return &h[i].status;
  return nullptr;
}

bool stayed_moving(const std::vector<ReceivedStatus>& h, std::size_t from) {
  return !first_where(h, from, [](const msg::Status& s) {
    if (moving_state(s.state)) return false;
    return s.state != HOLD ||
           std::string_view(s.state_reason).find("features stale") == std::string_view::npos;
  });
}

void close_window(FaultRig& rig, std::size_t from, FaultResult& r) {
  const auto& control = rig.controller_config().control;
  r.motion = judge_motion(motion_peaks(rig.op().history(), from, control.period_s()), control.gate);
  r.motion_judged = true;
  r.alive_after = !rig.controld().poll_exit().has_value();
  r.pass = r.pass && r.motion.within && r.alive_after;
}

std::string recover(FaultRig& rig) {
  auto& op = rig.op();
  // Arm needs the gate at rest: after a stop or a fault the ramp takes up to limits.hold_decel_s.
  op.mark();
  if (!op.wait_status(
          [](const msg::Status& s) {
            return (s.state == IDLE || s.state == FAULT) &&
                   std::all_of(std::begin(s.twist_cmd), std::end(s.twist_cmd),
                               [](double v) { return v == 0.0; });
          },
          3s))
    return "not at rest 3 s after the stop";
  const auto reset = op.command("reset", 3s);
  if (!reset || reset->ack_result != ACCEPTED) return "reset not accepted";
  const auto arm = op.command("arm", 3s);
  if (!arm || arm->ack_result != ACCEPTED)
    return "arm after reset not accepted: " + (arm ? str(arm->ack_reason) : "no acknowledgement");
  const double timeout_s = rig.files().features_timeout_s;
  op.mark();
  if (!op.wait_status(
          [&](const msg::Status& s) {
            return s.perception_alive && s.features_valid && s.feature_age_s >= 0 &&
                   s.feature_age_s < timeout_s;
          },
          10s))
    return "no fresh features after reset";
  const auto start = op.command("start", 3s);
  if (!start || start->ack_result != ACCEPTED)
    return "start after reset not accepted: " + (start ? str(start->ack_reason) : "no acknowledgement");
  if (!op.wait_status([](const msg::Status& s) { return s.state == SERVOING; }, 3s)) return "no servoing";
  return "reset, arm, start: servoing again";
}

CommandSender::CommandSender(const dds::Settings& settings, const std::string& name)
    : participant_(settings, name, dds::Role::operator_),
      writer_(participant_),
      base_(static_cast<std::uint64_t>(::getpid()) << 32) {
  if (!writer_.wait_for_readers(1, 5s))
    throw std::runtime_error("the command writer matched no reader in 5 s");
}

CommandSender::Sent CommandSender::send(DemoOperator& op, const std::string& verb,
                                        std::int64_t stamp_offset_ns, const std::string& sender,
                                        std::chrono::milliseconds timeout) {
  msg::Command c{};
  c.seq = ++seq_;
  c.request_id = base_ + c.seq;
  (void)msg::set_text(c.verb, verb);
  (void)msg::set_text(c.sender, sender);
  op.mark();
  Sent s;
  s.written_ns = clock::realtime_ns();
  c.stamp_ns = s.written_ns + stamp_offset_ns;
  writer_.write(c);
  const std::uint64_t id = c.request_id;
  s.ack = op.wait_status([id](const msg::Status& st) { return st.ack_request_id == id; }, timeout);
  return s;
}

Exit run_to_exit(const std::string& name, const std::vector<std::string>& argv, const std::string& log_path) {
  SupervisedProcess p(name, argv, log_path);
  const auto code = p.wait(30s);
  Exit e;
  if (code) {
    e.code = *code;
  } else {
    bool killed = false;
    p.stop(1s, killed);
  }
  e.log = tools::log_tail(log_path, 4000);
  return e;
}

DemoConfigFiles configs_only(const FaultEnv& env, const std::string& dir, const std::string& scheme,
                             const std::string& model) {
  DemoConfigInputs in = fault_config_inputs(env, dir, scheme);
  in.model_file = model;
  in.check_written = false;  // the startup faults hand ildvs-controld a model it must refuse itself
  return write_demo_configs(in);
}

std::string first_line_with(const std::string& log, const std::string& needle) {
  const auto at = log.find(needle);
  if (at == std::string::npos) return "";
  const auto begin = log.rfind('\n', at);
  const auto b = begin == std::string::npos ? 0 : begin + 1;
  return log.substr(b, log.find('\n', at) - b);
}

std::string last_line(const std::string& log) {
  std::string t = log;
  while (!t.empty() && t.back() == '\n')
    t.pop_back();
  const auto at = t.rfind('\n');
  return at == std::string::npos ? t : t.substr(at + 1);
}

}  // namespace ildvs::tools::fault
