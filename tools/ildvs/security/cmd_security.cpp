// `ildvs security`: make and validate the DDS Security set-up (docs/dds.md, "Security"). One file per verb.
#include "security_commands.hpp"
#include "subcommands.hpp"
#include "verb_table.hpp"

namespace ildvs::tools {
namespace {

constexpr Verb kVerbs[] = {
    {"init", "make a set-up: CA, one identity per role, signed governance and permissions",
     security::init_main},
    {"check", "validate a set-up and name every problem", security::check_main},
};

}  // namespace

int security_main(int argc, char** argv) {
  return run_verb(
      "security",
      "usage: ildvs security <verb> DIR [options]   (ildvs security <verb> --help for its options)\n\n"
      "DDS Security for ildvs: identities controld, perception, operator, observer.\n",
      kVerbs, argc, argv);
}

}  // namespace ildvs::tools
