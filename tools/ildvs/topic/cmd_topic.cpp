// `ildvs topic`: look inside a running ildvs system over DDS. Each verb lives in its own topic_<verb>.cpp.
#include "subcommands.hpp"
#include "topic/topic_common.hpp"
#include "verb_table.hpp"

namespace ildvs::tools {
namespace {

constexpr Verb kVerbs[] = {
    {"list", "participants, topics, types and QoS seen through DDS discovery", topic::list_main},
    {"echo", "print the samples of a topic (--json: one JSON object per line)", topic::echo_main},
    {"hz", "rate, jitter and sequence gaps of a topic", topic::hz_main},
    {"record", "record topics to a JSON Lines file", topic::record_main},
    {"replay", "publish a recording again with its original timing", topic::replay_main},
    {"pub", "send a command to the controller and show its acknowledgement", topic::pub_main},
};

}  // namespace

int topic_main(int argc, char** argv) {
  return run_verb("topic",
                  "usage: ildvs topic <verb> [options]   (ildvs topic <verb> --help for its options)\n\n"
                  "Inspect the ildvs DDS topics (features, command, status; ROS 2 names /ildvs/...).\n",
                  kVerbs, argc, argv);
}

}  // namespace ildvs::tools
