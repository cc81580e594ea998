#include "dds/security.hpp"

#include <filesystem>
#include <stdexcept>

#include "names/enum_names.hpp"

namespace ildvs::dds {

namespace {
constexpr names::EnumName<Role> role_table[] = {{Role::controld, "controld"},
                                                {Role::perception, "perception"},
                                                {Role::operator_, "operator"},
                                                {Role::observer, "observer"}};
static_assert(names::enum_names_complete(role_table, Role::observer));
}  // namespace

std::string_view role_name(Role role) {
  return names::enum_name(role_table, role, "?");
}

std::optional<Role> parse_role(std::string_view name) {
  return names::enum_value(role_table, name);
}

std::string role_names() {
  std::string s;
  for (Role r : kAllRoles)
    s += (s.empty() ? "" : ", ") + std::string(role_name(r));
  return s;
}

const SecurityPlugins& installed_security_plugins() {
  static const SecurityPlugins plugins{ILDVS_DDS_SECURITY_AUTH_LIB, ILDVS_DDS_SECURITY_AC_LIB,
                                       ILDVS_DDS_SECURITY_CRYPTO_LIB};
  return plugins;
}

std::vector<std::pair<std::string, std::string>> security_properties(const SecurityPlugins& plugins,
                                                                     const SecurityFiles& files, Role role) {
  const auto uri = [](const std::string& path) { return "file:" + path; };
  return {
      {"dds.sec.auth.library.path", plugins.authentication},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.access.library.path", plugins.access_control},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.crypto.library.path", plugins.cryptography},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.auth.identity_ca", uri(files.ca_certificate())},
      {"dds.sec.auth.identity_certificate", uri(files.identity_certificate(role))},
      {"dds.sec.auth.private_key", uri(files.identity_key(role))},
      {"dds.sec.access.permissions_ca", uri(files.ca_certificate())},
      {"dds.sec.access.governance", uri(files.governance())},
      {"dds.sec.access.permissions", uri(files.permissions(role))},
  };
}

void require_role_files(const SecurityFiles& files, Role role) {
  for (const std::string& path :
       {files.ca_certificate(), files.governance(), files.identity_certificate(role),
        files.identity_key(role), files.permissions(role)}) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw std::runtime_error("DDS security: identity '" + std::string(role_name(role)) + "' needs " + path +
                               ", which does not exist (make a set-up with `ildvs security init " +
                               files.dir + "`)");
  }
}

}  // namespace ildvs::dds
