// A test fake of the controller's command/status side (the real one is ildvs-controld, issue 5): subscribes
// to rt/ildvs/command, validates each command with the same shared validator the controller uses, applies
// only valid ones to a small state (state, scheme, split, target), and publishes rt/ildvs/status at 50 Hz
// with the acknowledgement. Prints "ready" once its endpoints exist. Used by the integration tests of `ildvs
// topic pub`.
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "command/command.hpp"
#include "dds/command_sample.hpp"
#include "dds/entity.hpp"

using namespace ildvs;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

void apply(const command::ValidatedCommand& c, msg::Status& s) {
  std::visit(
      [&](const auto& cmd) {
        using T = std::decay_t<decltype(cmd)>;
        if constexpr (std::is_same_v<T, command::Arm>) s.state = ildvs_msgs_msg_Status_Constants_STATE_ARMED;
        if constexpr (std::is_same_v<T, command::Start>)
          s.state = ildvs_msgs_msg_Status_Constants_STATE_SERVOING;
        if constexpr (std::is_same_v<T, command::Stop>) s.state = ildvs_msgs_msg_Status_Constants_STATE_IDLE;
        if constexpr (std::is_same_v<T, command::Reset>) s.state = ildvs_msgs_msg_Status_Constants_STATE_IDLE;
        if constexpr (std::is_same_v<T, command::SetScheme>) {
          s.scheme = static_cast<std::uint8_t>(cmd.scheme);
          if (cmd.split) s.sigma_split = static_cast<std::uint8_t>(*cmd.split);
        }
      },
      c.command);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DDS_YAML DOMAIN\n", argv[0]);
    return 2;
  }
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  dds::Settings settings = dds::load_settings(argv[1]);
  settings.domain_id = std::atoi(argv[2]);
  dds::Participant participant(settings, "fake controller (test)", dds::Role::controld);
  dds::Reader<msg::Command> commands(participant);
  dds::Writer<msg::Status> status_writer(participant);
  dds::WaitSet ws(participant);
  ws.attach(commands.data_condition(), 1);
  msg::Status status{};
  status.scheme = ildvs_msgs_msg_Status_Constants_SCHEME_ILDVS;
  std::printf("ready\n");
  std::fflush(stdout);
  std::int64_t next_status = ildvs::clock::monotonic_ns();
  while (!g_stop) {
    ws.wait(std::chrono::nanoseconds(std::max<std::int64_t>(0, next_status - ildvs::clock::monotonic_ns())));
    msg::Command c{};
    while (commands.take(c)) {
      ++status.commands_received;
      status.last_command_seq = c.seq;
      status.ack_request_id = c.request_id;
      msg::set_text_truncated(status.ack_verb, msg::text(c.verb));
      const auto r = command::validate_command(dds::command_text(c), ildvs::clock::realtime_ns());
      if (r.ok()) {
        apply(*r.command, status);
        status.ack_result = ildvs_msgs_msg_Status_Constants_ACK_ACCEPTED;
        msg::set_text_truncated(status.ack_reason, std::string(msg::text(c.verb)) + " applied");
      } else {
        ++status.commands_rejected;
        status.ack_result = ildvs_msgs_msg_Status_Constants_ACK_REJECTED;
        msg::set_text_truncated(status.ack_reason, r.error);
      }
      std::printf("command %s '%s': %s\n", c.verb, c.args, r.ok() ? "accepted" : r.error.c_str());
      std::fflush(stdout);
    }
    if (ildvs::clock::monotonic_ns() >= next_status) {
      ++status.seq;
      status.stamp_ns = ildvs::clock::realtime_ns();
      status_writer.write(status);
      next_status += 20'000'000;  // 50 Hz
    }
  }
  return 0;
}
