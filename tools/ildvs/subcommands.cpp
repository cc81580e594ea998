#include "subcommands.hpp"

#include <array>

namespace ildvs::tools {

std::span<const Subcommand> subcommands() {
  static constexpr std::array table{
      Subcommand{"demo", "the whole closed loop on a demonstration task: sim camera, perception, controller",
                 demo_main},
      Subcommand{"evaluate",
                 "the paper's comparison of DVS, IIL and IL-DVS on seeded trials (Table 1, figures)",
                 evaluate_main},
      Subcommand{"sim", "closed-loop point-feature visual-servoing simulation", sim_main},
      Subcommand{"fit-scene", "fit the simulated world (object, hand-eye) to demonstrations", fit_scene_main},
      Subcommand{"train", "train the NODE on demonstrations and write a model file", train_main},
      Subcommand{"rollout", "roll a NODE model out from a demonstration or given values (CSV, PNG)",
                 rollout_main},
      Subcommand{"node-check", "roll a NODE model out from perturbed starts: end errors, envelope exits",
                 node_check_main},
      Subcommand{"topic", "inspect the DDS topics: list, echo, hz, record, replay, pub", topic_main},
      Subcommand{"fault", "fault injection over the real processes: list, run (reactions, faults.md)",
                 fault_main},
      Subcommand{"security",
                 "DDS Security: make (init) and validate (check) the CA, identities and permissions",
                 security_main},
      Subcommand{"bus-check", "drive the robot bus at the control rate: lost frames, faults, round trip",
                 bus_check_main},
  };
  return table;
}

}  // namespace ildvs::tools
