// What `ildvs security check DIR` finds wrong with a set-up, one line per problem, each naming the file and
// what is wrong with it: a missing file, an expired or not-yet-valid certificate, a certificate or document
// signed by another CA, an unsigned or tampered document, a role without its grant, a private key readable by
// group or others, a key that does not match its certificate.
#pragma once

#include <string>
#include <vector>

#include "dds/security.hpp"

namespace ildvs::tools::security {

// Empty when the set-up is sound.
std::vector<std::string> check_setup(const dds::SecurityFiles& files);

}  // namespace ildvs::tools::security
