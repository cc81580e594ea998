// The table of `ildvs` subcommands. Each lives in its own cmd_<name>.cpp with an entry point of this
// signature, which receives argv starting at the subcommand's name and returns the process exit code.
#pragma once

#include <span>
#include <string_view>

namespace ildvs::tools {

using SubcommandMain = int (*)(int argc, char** argv);

struct Subcommand {
  std::string_view name;
  std::string_view summary;
  SubcommandMain run;
};

std::span<const Subcommand> subcommands();

int sim_main(int argc, char** argv);
int demo_main(int argc, char** argv);
int evaluate_main(int argc, char** argv);
int fit_scene_main(int argc, char** argv);
int train_main(int argc, char** argv);
int rollout_main(int argc, char** argv);
int node_check_main(int argc, char** argv);
int topic_main(int argc, char** argv);
int bus_check_main(int argc, char** argv);
int fault_main(int argc, char** argv);
int security_main(int argc, char** argv);

}  // namespace ildvs::tools
