#include "dds/settings.hpp"

#include <cstdlib>
#include <filesystem>

#include "dds/network_scope.hpp"

namespace ildvs::dds {
namespace {

std::int64_t ms_to_ns(double ms) {
  return static_cast<std::int64_t>(ms * 1e6);
}

std::string relative_to_file(const config::Node& node, const std::string& path) {
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::path(node.file()).parent_path() / p;
  return std::filesystem::absolute(p).lexically_normal().string();
}

SecuritySettings read_security(const config::Node& sec) {
  SecuritySettings s;
  s.enabled = sec.get<bool>("enabled");
  s.allow_unsecured_network = sec.get_or<bool>("allow_unsecured_network", false);
  if (sec.has("dir")) s.dir = relative_to_file(sec, sec.get<std::string>("dir"));
  if (s.enabled) {
    if (s.dir.empty()) sec.fail("dir", "required when security is enabled");
    std::error_code ec;
    if (!std::filesystem::is_directory(s.dir, ec))
      sec.fail("dir",
               "no such directory '" + s.dir + "' (make one with `ildvs security init " + s.dir + "`)");
  }
  return s;
}

}  // namespace

Settings read_settings(const config::Node& root) {
  Settings s;
  s.domain_id = root.get<int>("domain_id");
  // Cyclone maps domain d to UDP ports 7400 + 250 d (+ offsets): above 232 they leave the 16-bit range.
  if (s.domain_id < 0 || s.domain_id > 232) root.fail("domain_id", "must be in [0, 232]");
  const auto xml = root.get<std::string>("cyclone_config");
  std::filesystem::path p(xml);
  if (p.is_relative()) p = std::filesystem::path(root.file()).parent_path() / p;
  if (!config::is_regular_file(p.string())) root.fail("cyclone_config", "no such file '" + p.string() + "'");
  s.cyclone_config = std::filesystem::absolute(p).lexically_normal().string();
  if (auto qos = root.optional_child("qos")) {
    s.qos.features_deadline_ns = ms_to_ns(qos->number_or("features_deadline_ms", 100, 1, 60'000));
    s.qos.features_lease_ns = ms_to_ns(qos->number_or("features_lease_ms", 500, 1, 60'000));
    s.qos.status_deadline_ns = ms_to_ns(qos->number_or("status_deadline_ms", 100, 1, 60'000));
  }
  if (auto sec = root.optional_child("security")) s.security = read_security(*sec);
  // Cyclone's access-control plugin parses domain ids in the governance and permissions documents as 0..230.
  if (s.security.enabled && s.domain_id > 230)
    root.fail("domain_id", "must be in [0, 230] with DDS security on");
  if (!s.security.enabled && !s.security.allow_unsecured_network &&
      !is_loopback_only_config(s.cyclone_config))
    root.fail(
        "cyclone_config",
        "'" + s.cyclone_config +
            "' reaches the network, and DDS security is off: set security.enabled: true (with a set-up "
            "from `ildvs security init`), or security.allow_unsecured_network: true to run unprotected");
  root.reject_unknown_keys();
  return s;
}

Settings load_settings(const std::string& yaml_path) {
  return read_settings(config::Node::load_file(yaml_path));
}

std::string default_settings_path() {
  if (const char* env = std::getenv("ILDVS_DDS_CONFIG"); env && *env) return env;
  const std::filesystem::path installed = std::filesystem::path(ILDVS_CONFIG_DIR) / "dds.yaml";
  // The checkout's config only for a binary that runs from this build tree: an installed tool on the robot PC
  // must read the installed file even where the checkout it was built from still exists.
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  const std::string build_dir = ILDVS_BUILD_DIR "/";
  if (!ec && exe.compare(0, build_dir.size(), build_dir) == 0) {
    const std::filesystem::path in_tree = std::filesystem::path(ILDVS_SOURCE_CONFIG_DIR) / "dds.yaml";
    if (std::filesystem::is_regular_file(in_tree)) return in_tree.string();
  }
  return installed.string();
}

}  // namespace ildvs::dds
