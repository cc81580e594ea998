// The pure parts of DDS Security: which Cyclone XML counts as loopback-only, the start-up mode line (and the
// refused combination), and the participant properties for a role.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "dds/network_scope.hpp"
#include "dds/security.hpp"
#include "dds/security_mode.hpp"

namespace ildvs::dds {
namespace {

std::string xml(const std::string& general, const std::string& discovery = "") {
  return "<CycloneDDS><Domain Id=\"any\"><General>" + general + "</General><Discovery>" + discovery +
         "</Discovery></Domain></CycloneDDS>";
}

TEST(NetworkScope, LoopbackInterfacesAndPeersOnly) {
  EXPECT_TRUE(is_loopback_only_xml(xml("<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>",
                                       "<Peers><Peer address=\"127.0.0.1\"/></Peers>")));
  EXPECT_TRUE(
      is_loopback_only_xml(xml("<Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>")));
  EXPECT_TRUE(is_loopback_only_xml(xml("<NetworkInterfaceAddress>lo</NetworkInterfaceAddress>")));
  EXPECT_TRUE(is_loopback_only_xml(xml("<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>",
                                       "<Peers><Peer address=\"localhost:7410\"/></Peers>")));
}

TEST(NetworkScope, AnythingElseIsNetworked) {
  EXPECT_FALSE(is_loopback_only_xml("<CycloneDDS/>"));  // Cyclone chooses an interface
  EXPECT_FALSE(is_loopback_only_xml(xml("<Interfaces><NetworkInterface name=\"eth0\"/></Interfaces>")));
  EXPECT_FALSE(is_loopback_only_xml(
      xml("<Interfaces><NetworkInterface name=\"lo\"/><NetworkInterface name=\"eth0\"/></Interfaces>")));
  EXPECT_FALSE(is_loopback_only_xml(xml("<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>",
                                        "<Peers><Peer address=\"192.168.10.2\"/></Peers>")));
  EXPECT_FALSE(is_loopback_only_xml(xml("<NetworkInterfaceAddress>192.168.1.4</NetworkInterfaceAddress>")));
}

TEST(NetworkScope, CommentsDoNotCount) {
  EXPECT_TRUE(is_loopback_only_xml(xml("<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>",
                                       "<!-- <Peers><Peer address=\"10.0.0.1\"/></Peers> -->")));
  EXPECT_FALSE(is_loopback_only_xml(xml("<!-- <NetworkInterface name=\"lo\"/> -->")));
}

TEST(NetworkScope, TheShippedFiles) {
  EXPECT_TRUE(is_loopback_only_config(std::string(ILDVS_TEST_CONFIG_DIR) + "/cyclonedds-loopback.xml"));
  EXPECT_FALSE(is_loopback_only_config(std::string(ILDVS_TEST_CONFIG_DIR) + "/cyclonedds-network.xml"));
  EXPECT_THROW(is_loopback_only_config("/nonexistent/cyclone.xml"), std::runtime_error);
}

TEST(SecurityMode, LinesAndTheRefusal) {
  Settings s;
  s.cyclone_config = "/etc/ildvs/cyclonedds-network.xml";
  EXPECT_EQ(security_mode_line(s, true, Role::controld), "DDS security off: loopback only");
  try {
    security_mode_line(s, false, Role::controld);
    FAIL() << "a networked unsecured configuration must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/etc/ildvs/cyclonedds-network.xml' reaches the network"),
              std::string::npos);
  }
  s.security.allow_unsecured_network = true;
  EXPECT_EQ(
      security_mode_line(s, false, Role::operator_).rfind("WARNING: DDS security OFF on a networked", 0), 0u);
  s.security.enabled = true;
  s.security.dir = "/etc/ildvs/security";
  EXPECT_EQ(security_mode_line(s, false, Role::perception),
            "DDS security on: identity perception, set-up /etc/ildvs/security");
}

TEST(SecurityProperties, EveryPluginAndTheRolesFiles) {
  const SecurityPlugins plugins{"/p/auth.so", "/p/ac.so", "/p/crypto.so"};
  const auto props = security_properties(plugins, SecurityFiles{"/s"}, Role::operator_);
  const std::map<std::string, std::string> m(props.begin(), props.end());
  EXPECT_EQ(m.size(), props.size());  // no key twice
  EXPECT_EQ(m.at("dds.sec.auth.library.path"), "/p/auth.so");
  EXPECT_EQ(m.at("dds.sec.auth.library.init"), "init_authentication");
  EXPECT_EQ(m.at("dds.sec.access.library.finalize"), "finalize_access_control");
  EXPECT_EQ(m.at("dds.sec.crypto.library.path"), "/p/crypto.so");
  EXPECT_EQ(m.at("dds.sec.auth.identity_ca"), "file:/s/ca/ca_cert.pem");
  EXPECT_EQ(m.at("dds.sec.auth.identity_certificate"), "file:/s/operator/identity_cert.pem");
  EXPECT_EQ(m.at("dds.sec.auth.private_key"), "file:/s/operator/identity_key.pem");
  EXPECT_EQ(m.at("dds.sec.access.permissions"), "file:/s/operator/permissions.p7s");
  EXPECT_EQ(m.at("dds.sec.access.governance"), "file:/s/governance.p7s");
  EXPECT_EQ(m.at("dds.sec.access.permissions_ca"), "file:/s/ca/ca_cert.pem");
}

TEST(SecurityProperties, InstalledPluginsAreFullPathsThatExist) {
  const auto& p = installed_security_plugins();
  for (const std::string& path : {p.authentication, p.access_control, p.cryptography}) {
    EXPECT_EQ(path.front(), '/') << path;
    EXPECT_TRUE(std::filesystem::exists(path)) << path;
  }
}

TEST(Roles, NamesRoundTrip) {
  for (Role r : kAllRoles)
    EXPECT_EQ(parse_role(role_name(r)), r);
  EXPECT_EQ(role_name(Role::operator_), "operator");
  EXPECT_FALSE(parse_role("admin"));
}

}  // namespace
}  // namespace ildvs::dds
