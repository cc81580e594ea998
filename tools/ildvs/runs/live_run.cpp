#include "runs/live_run.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "dds/settings.hpp"
#include "runs/supervised_process.hpp"
#include "topic/topic_common.hpp"

namespace ildvs::tools {
namespace {

using namespace std::chrono_literals;

}  // namespace

std::string log_tail(const std::string& path, std::size_t bytes) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return "";
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  std::fseek(f, std::max(0L, size - static_cast<long>(bytes)), SEEK_SET);
  std::string text(static_cast<std::size_t>(std::min<long>(size, static_cast<long>(bytes))), '\0');
  text.resize(std::fread(text.data(), 1, text.size(), f));
  std::fclose(f);
  return text;
}

LiveRunResult run_live(const LiveRunConfig& c) {
  LiveRunResult r;
  const dds::Settings settings = dds::load_settings(c.files.dds);
  DemoOperator op(settings, c.out_dir + "/status.jsonl");
  const auto fail = [&](const std::string& what, const SupervisedProcess* p) {
    r.error = what;
    if (p) r.error += "\n--- " + p->name() + " (" + p->log_path() + "):\n" + log_tail(p->log_path());
    return r;
  };

  std::unique_ptr<SupervisedProcess> robot;
  if (!c.simrobot.empty()) {
    std::vector<std::string> argv{c.simrobot};
    argv.insert(argv.end(), c.simrobot_args.begin(), c.simrobot_args.end());
    try {
      robot = start_simrobot(argv, c.out_dir + "/simrobot.log", 20s);
    } catch (const std::exception& e) {
      r.error = e.what();
      return r;
    }
  }
  auto controld = std::make_unique<SupervisedProcess>(
      "ildvs-controld", std::vector<std::string>{c.controld, "--config", c.files.controld},
      c.out_dir + "/controld.log");
  if (!op.wait_status([](const msg::Status&) { return true; }, 15s)) {
    return fail(
        controld->poll_exit() ? "ildvs-controld exited at start-up" : "no status from ildvs-controld in 15 s",
        controld.get());
  }
  auto perception = std::make_unique<SupervisedProcess>(
      "ildvs-perception", std::vector<std::string>{c.perception, "--config", c.files.perception},
      c.out_dir + "/perception.log");
  if (!op.wait_valid_features(20s)) {
    return fail(perception->poll_exit() ? "ildvs-perception exited at start-up"
                                        : "no valid features (the target in view) in 20 s",
                perception.get());
  }
  // The controller starts only on valid features (the target in view) it has accepted within its timeout:
  // wait until its status says so (a start refused because freshness lapsed in between is retried on the next
  // such status).
  const double timeout_s = c.files.features_timeout_s;
  const auto controller_has_features = [timeout_s](const msg::Status& s) {
    return s.perception_alive && s.features_valid && s.last_feature_seq > 0 && s.feature_age_s >= 0.0 &&
           s.feature_age_s < timeout_s;
  };
  const auto arm = op.command("arm", 5s);
  if (!arm || arm->ack_result != ildvs_msgs_msg_Status_Constants_ACK_ACCEPTED) {
    return fail("arm: " + (arm ? "rejected: " + std::string(msg::text(arm->ack_reason))
                               : "no acknowledgement in 5 s"),
                controld.get());
  }
  std::optional<msg::Status> started;
  for (int attempt = 0; attempt < 3 && !started; ++attempt) {
    op.mark();
    if (!op.wait_status(controller_has_features, 10s))
      return fail("the controller reports no fresh features in 10 s", perception.get());
    const auto ack = op.command("start", 5s);
    if (!ack) return fail("start: no acknowledgement in 5 s", controld.get());
    if (ack->ack_result == ildvs_msgs_msg_Status_Constants_ACK_ACCEPTED) {
      started = ack;
    } else if (attempt == 2) {
      return fail("start: rejected: " + std::string(msg::text(ack->ack_reason)), controld.get());
    }
  }
  r.started = true;
  r.start_stamp_ns = started->stamp_ns;
  const std::size_t first = op.history().size() - 1;  // the acknowledging sample
  op.reset_feature_counts();

  r.outcome = "duration";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(c.duration_s);
  std::optional<std::chrono::steady_clock::time_point> converged_at;
  std::size_t reported = first;
  while (!topic::stop_requested()) {
    op.pump(100ms);
    const auto now = std::chrono::steady_clock::now();
    for (; reported < op.history().size(); ++reported) {
      const msg::Status& s = op.history()[reported].status;
      if (c.on_status) c.on_status(s, static_cast<double>(s.stamp_ns - r.start_stamp_ns) * 1e-9);
    }
    const msg::Status& s = op.history().back().status;
    if (s.state == ildvs_msgs_msg_Status_Constants_STATE_FAULT) {
      r.outcome = "fault: " + std::string(msg::text(s.fault_reason));
      break;
    }
    const double t = static_cast<double>(s.stamp_ns - r.start_stamp_ns) * 1e-9;
    if (c.stop_when_converged) {
      if (s.state == ildvs_msgs_msg_Status_Constants_STATE_CONVERGED && !converged_at) converged_at = now;
      if (converged_at && now - *converged_at >= std::chrono::duration<double>(c.settle_s)) {
        r.outcome = "converged";
        break;
      }
    } else if (t >= c.duration_s) {
      break;
    }
    if (controld->poll_exit() || perception->poll_exit() || (robot && robot->poll_exit())) {
      r.outcome = (controld->poll_exit()     ? "ildvs-controld"
                   : perception->poll_exit() ? "ildvs-perception"
                                             : "ildvs-simrobot") +
                  std::string(" exited");
      break;
    }
    if (now >= deadline + 2s) break;  // wall-clock safety net: status stopped coming
  }
  if (topic::stop_requested()) r.outcome = "interrupted";

  op.pump(0ms);
  r.features = op.feature_counts();
  for (std::size_t i = first; i < op.history().size(); ++i)
    r.history.push_back(op.history()[i]);
  bool killed = false;
  r.controld_exit = controld->stop(10s, killed);
  r.killed |= killed;
  r.perception_exit = perception->stop(5s, killed);
  r.killed |= killed;
  if (robot) {
    r.simrobot_exit = robot->stop(5s, killed);
    r.killed |= killed;
  }
  return r;
}

std::unique_ptr<SupervisedProcess> start_simrobot(const std::vector<std::string>& argv,
                                                  const std::string& log_path,
                                                  std::chrono::milliseconds timeout) {
  auto robot = std::make_unique<SupervisedProcess>("ildvs-simrobot", argv, log_path);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (log_tail(log_path, 1 << 16).find("simrobot: ready") == std::string::npos) {
    if (robot->poll_exit())
      throw std::runtime_error("ildvs-simrobot exited during start-up:\n" + log_tail(log_path));
    if (std::chrono::steady_clock::now() > deadline)
      throw std::runtime_error("ildvs-simrobot not ready in " + std::to_string(timeout.count()) + " ms:\n" +
                               log_tail(log_path));
    std::this_thread::sleep_for(20ms);  // polling its log: a condition with a deadline
  }
  return robot;
}

}  // namespace ildvs::tools
