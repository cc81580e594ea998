// `ildvs topic`: look inside a running ildvs system over DDS. Each verb lives in its own topic_<verb>.cpp.
#include <cstdio>
#include <cstring>
#include <exception>

#include "config/yaml_config.hpp"
#include "dds/error.hpp"
#include "subcommands.hpp"
#include "topic_common.hpp"

namespace ildvs::tools {
namespace {

struct Verb {
  const char* name;
  const char* summary;
  int (*run)(int, char**);
};

constexpr Verb kVerbs[] = {
    {"list", "participants, topics, types and QoS seen through DDS discovery", topic::list_main},
    {"echo", "print the samples of a topic (--json: one JSON object per line)", topic::echo_main},
    {"hz", "rate, jitter and sequence gaps of a topic", topic::hz_main},
    {"record", "record topics to a JSON Lines file", topic::record_main},
    {"replay", "publish a recording again with its original timing", topic::replay_main},
    {"pub", "send a command to the controller and show its acknowledgement", topic::pub_main},
};

void print_help(std::FILE* out) {
  std::fprintf(
      out,
      "usage: ildvs topic <verb> [options]   (ildvs topic <verb> --help for its options)\n\n"
      "Inspect the ildvs DDS topics (features, command, status; ROS 2 names /ildvs/...).\n\nverbs:\n");
  for (const auto& v : kVerbs)
    std::fprintf(out, "  %-8s %s\n", v.name, v.summary);
}

}  // namespace

int topic_main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_help(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  for (const auto& v : kVerbs) {
    if (std::strcmp(argv[1], v.name) != 0) continue;
    try {
      return v.run(argc - 1, argv + 1);
    } catch (const config::ConfigError& e) {
      std::fprintf(stderr, "ildvs topic %s: %s\n", v.name, e.what());
      return 2;
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "ildvs topic %s: %s\n", v.name, e.what());
      return 2;
    } catch (const dds::Error& e) {
      std::fprintf(stderr, "ildvs topic %s: DDS error: %s\n", v.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "ildvs topic: unknown verb '%s'\n", argv[1]);
  print_help(stderr);
  return 2;
}

}  // namespace ildvs::tools
