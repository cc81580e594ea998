// DDS Security for ildvs: which identity (role) a process speaks as, where a role's files live in a set-up
// made by `ildvs security init`, and the participant QoS properties that make Cyclone load the
// authentication, access-control and cryptography plugins with them.
//
// A set-up directory (docs/dds.md, "Security"):
//   ca/ca_cert.pem                  the CA: identity CA and permissions CA of every role
//   ca/ca_key.pem                   the CA's private key (only needed to re-sign; keep it off the robot PC)
//   governance.p7s                  the domain's governance document, signed by the CA (S/MIME)
//   <role>/identity_cert.pem        the role's certificate (subject CN=<role>), signed by the CA
//   <role>/identity_key.pem         the role's private key (0600, readable only by the user running it)
//   <role>/permissions.p7s          the role's permissions document, signed by the CA (S/MIME)
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ildvs::dds {

// The identities of a secured domain and their rights (the permissions documents of `ildvs security init`):
// controld publishes status and reads features and commands; perception publishes features only; operator
// publishes commands and reads status; observer only reads status.
enum class Role { controld, perception, operator_, observer };

inline constexpr std::array kAllRoles{Role::controld, Role::perception, Role::operator_, Role::observer};

std::string_view role_name(Role role);  // "controld", "perception", "operator", "observer"
std::optional<Role> parse_role(std::string_view name);
std::string role_names();  // "controld, perception, operator, observer" for error messages

struct SecuritySettings {
  bool enabled = false;
  std::string dir;                       // absolute path of the set-up directory (when enabled)
  bool allow_unsecured_network = false;  // run unsecured on a networked Cyclone config (warns loudly)
};

// The files of one set-up directory (layout above).
struct SecurityFiles {
  std::string dir;
  std::string ca_certificate() const { return dir + "/ca/ca_cert.pem"; }
  std::string ca_key() const { return dir + "/ca/ca_key.pem"; }
  std::string governance() const { return dir + "/governance.p7s"; }
  std::string role_dir(Role r) const { return dir + "/" + std::string(role_name(r)); }
  std::string identity_certificate(Role r) const { return role_dir(r) + "/identity_cert.pem"; }
  std::string identity_key(Role r) const { return role_dir(r) + "/identity_key.pem"; }
  std::string permissions(Role r) const { return role_dir(r) + "/permissions.p7s"; }
};

// The plugin libraries found by CMake at configure time (shared/dds/CMakeLists.txt).
struct SecurityPlugins {
  std::string authentication;
  std::string access_control;
  std::string cryptography;
};
const SecurityPlugins& installed_security_plugins();

// The dds.sec.* participant properties for `role` in the set-up `dir` (pure: no file is read). Files are
// given to Cyclone as "file:<absolute path>".
std::vector<std::pair<std::string, std::string>> security_properties(const SecurityPlugins& plugins,
                                                                     const SecurityFiles& files, Role role);

// Throws std::runtime_error naming the first file of `role` that a participant needs and that is missing
// (Cyclone's own error for a missing file is a bare "dds_create_participant: Error").
void require_role_files(const SecurityFiles& files, Role role);

}  // namespace ildvs::dds
