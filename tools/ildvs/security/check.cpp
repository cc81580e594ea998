// `ildvs security check DIR`: validates a set-up made by `ildvs security init` (setup_check.hpp says what is
// checked) and prints one line per problem; exit 1 when there is any.
#include <cstdio>
#include <filesystem>

#include "cli/args.hpp"
#include "security_commands.hpp"
#include "setup_check.hpp"

namespace ildvs::tools::security {

int check_main(int argc, char** argv) {
  cli::ArgParser args(
      "ildvs security check",
      "Validate a DDS Security set-up: certificates (validity, issuer, matching keys, key file "
      "modes) and the signed governance and permissions documents.");
  std::string dir;
  args.positional("DIR", dir, "the set-up directory (config/dds.yaml's security.dir)")
      .epilog("exit status: 0 sound, 1 problems (one line each on stdout), 2 bad arguments");
  if (auto rc = args.parse(argc, argv)) return *rc;
  const dds::SecurityFiles files{std::filesystem::absolute(dir).lexically_normal().string()};
  const auto problems = check_setup(files);
  for (const auto& p : problems)
    std::printf("%s\n", p.c_str());
  if (!problems.empty()) return 1;
  std::printf("%s: DDS Security set-up OK (CA, governance, %zu identities with their permissions)\n",
              files.dir.c_str(), dds::kAllRoles.size());
  return 0;
}

}  // namespace ildvs::tools::security
