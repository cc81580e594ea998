// `ildvs topic pub command VERB [ARGS]`: sends one command to the controller and waits for its
// acknowledgement in rt/ildvs/status (ack_request_id = the command's request_id). Arguments are checked here
// with the controller's own validator first, so a typo never leaves the operator's machine (--no-check sends
// it anyway, to test the controller's rejection).
#include <chrono>
#include <cstdio>
#include <random>

#include "command/command.hpp"
#include "dds/command_sample.hpp"
#include "dds/entity.hpp"
#include "topic/topic_common.hpp"

namespace ildvs::tools::topic {
namespace {

constexpr int kExitAccepted = 0;
constexpr int kExitNoAck = 1;
constexpr int kExitRejected = 3;

std::uint64_t random_request_id() {
  std::random_device rd;
  const std::uint64_t id = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  return id == 0 ? 1 : id;  // 0 means "no request" in Status.ack_request_id
}

}  // namespace

int pub_main(int argc, char** argv) {
  cli::ArgParser args("ildvs topic pub",
                      "Send a command to the controller and wait for its acknowledgement.");
  std::string topic_name, verb;
  std::vector<std::string> words;
  double timeout = 3.0;
  bool no_check = false, no_wait = false;
  std::uint64_t request_id = 0;
  std::string sender = operator_name();
  DdsOptions dds_options;
  args.positional("TOPIC", topic_name,
                  "command (the only topic operators publish; replay publishes recordings)")
      .positional("VERB", verb, "the command verb (see below)")
      .rest("ARGS", words, "the verb's arguments")
      .option("--timeout", timeout, "seconds to wait for the controller to match and to acknowledge")
      .option("--request-id", request_id, "request id to send (0: a random one)")
      .option(
          "--sender", sender,
          "who is commanding (default: user@host); the controller takes commands from one sender at a time, "
          "and a stop from anyone releases it")
      .flag("--no-check", no_check, "skip the local argument check (to test the controller's rejection)")
      .flag("--no-wait", no_wait, "do not wait for the acknowledgement")
      .epilog(
          "verbs:\n" + command::verb_usage() +
          "\nexit status: 0 accepted, 1 no controller or no acknowledgement, 2 bad arguments, 3 rejected");
  add_dds_options(args, dds_options);
  add_identity_option(args, dds_options, dds::Role::operator_);
  if (auto rc = args.parse(argc, argv)) return *rc;
  const dds::TopicSpec* spec = lookup_topic("ildvs topic pub", topic_name);
  if (!spec) return 2;
  if (spec->id != dds::TopicId::command) {
    std::fprintf(stderr, "ildvs topic pub: only the command topic can be published (got %s)\n",
                 std::string(spec->short_name).c_str());
    return 2;
  }
  if (!(timeout > 0)) throw std::invalid_argument("--timeout must be > 0");
  std::string arg_text;
  for (const auto& w : words)
    arg_text += (arg_text.empty() ? "" : " ") + w;

  msg::Command cmd{};
  cmd.seq = 1;
  cmd.request_id = request_id ? request_id : random_request_id();
  if (!msg::set_text(cmd.verb, verb)) throw std::invalid_argument("verb longer than 31 characters");
  if (!msg::set_text(cmd.args, arg_text)) throw std::invalid_argument("arguments longer than 255 characters");
  if (sender.empty() || !msg::set_text(cmd.sender, sender))
    throw std::invalid_argument("--sender must be 1 to 63 characters");
  cmd.stamp_ns = ildvs::clock::realtime_ns();
  if (!no_check) {
    const auto checked = command::validate_command(dds::command_text(cmd), ildvs::clock::realtime_ns());
    if (!checked.ok()) {
      std::fprintf(stderr, "ildvs topic pub: %s (not sent)\n", checked.error.c_str());
      return 2;
    }
  }

  const auto wait =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(timeout));
  dds::Participant participant(load_settings(dds_options), participant_name("pub"), identity(dds_options));
  dds::Reader<msg::Status> status(participant);
  dds::Writer<msg::Command> writer(participant);
  if (!writer.wait_for_readers(1, wait)) {
    std::fprintf(stderr, "ildvs topic pub: no controller subscribes to %s (waited %g s); not sent\n",
                 std::string(spec->dds_name).c_str(), timeout);
    return kExitNoAck;
  }
  if (!no_wait && !status.wait_for_writers(1, wait)) {
    std::fprintf(stderr, "ildvs topic pub: nobody publishes rt/ildvs/status (waited %g s); not sent\n",
                 timeout);
    return kExitNoAck;
  }
  cmd.stamp_ns =
      ildvs::clock::realtime_ns();  // again: matching took time, and the controller rejects stale commands
  writer.write(cmd);
  std::printf("sent %s%s%s (request %llu)\n", verb.c_str(), arg_text.empty() ? "" : " ", arg_text.c_str(),
              static_cast<unsigned long long>(cmd.request_id));
  std::fflush(stdout);
  if (no_wait) {
    dds_wait_for_acks(writer.handle(), wait.count());
    return kExitAccepted;
  }

  dds::WaitSet ws(participant);
  ws.attach(status.data_condition(), 1);
  const auto end = std::chrono::steady_clock::now() + wait;
  msg::Status s{};
  while (std::chrono::steady_clock::now() < end) {
    ws.wait(std::chrono::milliseconds(50));
    while (status.take(s)) {
      if (s.ack_request_id != cmd.request_id) continue;
      const bool accepted = s.ack_result == ildvs_msgs_msg_Status_Constants_ACK_ACCEPTED;
      std::printf("%s: %s\n", accepted ? "accepted" : "rejected",
                  std::string(msg::text(s.ack_reason)).c_str());
      return accepted ? kExitAccepted : kExitRejected;
    }
  }
  std::fprintf(stderr, "ildvs topic pub: no acknowledgement of request %llu in status within %g s\n",
               static_cast<unsigned long long>(cmd.request_id), timeout);
  return kExitNoAck;
}

}  // namespace ildvs::tools::topic
