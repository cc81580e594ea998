// The dispatch of a subcommand family with verbs (`ildvs topic <verb>`, `ildvs security <verb>`): help, the
// unknown-verb error, and the exit codes of the errors the verbs throw (bad configuration or arguments 2, a
// DDS failure 1; anything else reaches `ildvs`'s main, which exits 1).
#pragma once

#include <span>

namespace ildvs::tools {

struct Verb {
  const char* name;
  const char* summary;
  int (*run)(int, char**);
};

// argv[0] is the family's name (e.g. "topic"); `usage` the first lines of its help.
int run_verb(const char* family, const char* usage, std::span<const Verb> verbs, int argc, char** argv);

}  // namespace ildvs::tools
