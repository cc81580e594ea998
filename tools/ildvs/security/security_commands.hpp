// The `ildvs security` subcommands, one file each: init (make a set-up), check (validate one).
#pragma once

namespace ildvs::tools::security {

int init_main(int argc, char** argv);
int check_main(int argc, char** argv);

}  // namespace ildvs::tools::security
