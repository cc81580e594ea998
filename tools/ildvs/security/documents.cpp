#include "documents.hpp"

#include <ctime>
#include <regex>

#include "dds/topics.hpp"

namespace ildvs::tools::security {
namespace {

constexpr const char* kDomains = "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

std::string iso_time(std::int64_t unix_seconds) {
  return utc_text(unix_seconds, "%Y-%m-%dT%H:%M:%S");
}

std::string topic_name(dds::TopicId id) {
  return std::string(dds::topic_spec(id).dds_name);
}

std::string topics_element(const char* kind, const std::vector<std::string>& topics) {
  if (topics.empty()) return "";
  std::string s = "        <" + std::string(kind) + "><topics>";
  for (const auto& t : topics)
    s += "<topic>" + t + "</topic>";
  return s + "</topics></" + kind + ">\n";
}

}  // namespace

std::string utc_text(std::int64_t unix_seconds, const char* format) {
  const std::time_t t = static_cast<std::time_t>(unix_seconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

const char* protection_kind(Protection p) {
  return p == Protection::encrypt ? "ENCRYPT" : "SIGN";
}

std::string governance_xml(Protection p) {
  const std::string kind = protection_kind(p);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_governance.xsd\">\n"
         "  <domain_access_rules>\n"
         "    <domain_rule>\n"
         "      " +
         std::string(kDomains) +
         "\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>" +
         kind +
         "</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>" +
         kind +
         "</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>" +
         kind +
         "</rtps_protection_kind>\n"
         "      <topic_access_rules>\n"
         "        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>" +
         kind +
         "</metadata_protection_kind>\n"
         "          <data_protection_kind>" +
         kind +
         "</data_protection_kind>\n"
         "        </topic_rule>\n"
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
}

Rights rights_of(dds::Role role, bool simulation) {
  const std::string features = topic_name(dds::TopicId::features);
  const std::string command = topic_name(dds::TopicId::command);
  const std::string status = topic_name(dds::TopicId::status);
  switch (role) {
    case dds::Role::controld:
      return {{status}, {features, command}};
    case dds::Role::perception:
      return {{features}, simulation ? std::vector<std::string>{status} : std::vector<std::string>{}};
    case dds::Role::operator_:
      return {{command},
              simulation ? std::vector<std::string>{status, features} : std::vector<std::string>{status}};
    case dds::Role::observer:
      return {{}, {status}};
  }
  return {};
}

std::string permissions_xml(const std::string& grant_name, const std::string& subject, const Rights& rights,
                            std::int64_t not_before_unix, std::int64_t not_after_unix) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n"
         "    <grant name=\"" +
         grant_name +
         "\">\n"
         "      <subject_name>" +
         subject +
         "</subject_name>\n"
         "      <validity><not_before>" +
         iso_time(not_before_unix) + "</not_before><not_after>" + iso_time(not_after_unix) +
         "</not_after></validity>\n"
         "      <allow_rule>\n"
         "        " +
         kDomains + "\n" + topics_element("publish", rights.publish) +
         topics_element("subscribe", rights.subscribe) +
         "      </allow_rule>\n"
         "      <default>DENY</default>\n"
         "    </grant>\n"
         "  </permissions>\n"
         "</dds>\n";
}

std::vector<std::string> grant_subjects(const std::string& permissions_xml) {
  static const std::regex subject("<subject_name>\\s*([^<]*?)\\s*</subject_name>");
  std::vector<std::string> out;
  for (std::sregex_iterator it(permissions_xml.begin(), permissions_xml.end(), subject), end; it != end; ++it)
    out.push_back((*it)[1].str());
  return out;
}

}  // namespace ildvs::tools::security
