#include "dds/network_scope.hpp"

#include <regex>
#include <stdexcept>

#include "fileio/read_file.hpp"

namespace ildvs::dds {
namespace {

std::string without_comments(const std::string& xml) {
  static const std::regex comment("<!--[\\s\\S]*?-->");
  return std::regex_replace(xml, comment, "");
}

bool is_loopback_address(const std::string& a) {
  return a == "localhost" || a == "::1" || a.rfind("127.", 0) == 0;
}

// The value of attribute `name` in an element's attribute text, or "" when absent.
std::string attribute(const std::string& attrs, const std::string& name) {
  const std::regex re("\\b" + name + "\\s*=\\s*\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(attrs, m, re) ? m[1].str() : "";
}

}  // namespace

bool is_loopback_only_xml(const std::string& xml_text) {
  const std::string xml = without_comments(xml_text);
  int interfaces = 0;
  static const std::regex iface("<NetworkInterface\\b([^>]*)>");
  for (std::sregex_iterator it(xml.begin(), xml.end(), iface), end; it != end; ++it) {
    const std::string attrs = (*it)[1].str();
    const std::string name = attribute(attrs, "name");
    const std::string address = attribute(attrs, "address");
    if (!(name == "lo" || (name.empty() && is_loopback_address(address)))) return false;
    ++interfaces;
  }
  // The older single-interface form.
  static const std::regex legacy("<NetworkInterfaceAddress>\\s*([^<\\s]*)\\s*<");
  for (std::sregex_iterator it(xml.begin(), xml.end(), legacy), end; it != end; ++it) {
    const std::string v = (*it)[1].str();
    if (!(v == "lo" || is_loopback_address(v))) return false;
    ++interfaces;
  }
  if (interfaces == 0) return false;
  static const std::regex peer("<Peer\\b([^>]*)>");
  for (std::sregex_iterator it(xml.begin(), xml.end(), peer), end; it != end; ++it) {
    std::string address = attribute((*it)[1].str(), "address");
    if (const auto colon = address.rfind(':'); colon != std::string::npos && address != "::1")
      address = address.substr(0, colon);  // "127.0.0.1:7410"
    if (!is_loopback_address(address)) return false;
  }
  return true;
}

bool is_loopback_only_config(const std::string& xml_path) {
  const std::optional<std::string> text = fileio::read_file(xml_path);
  if (!text) throw std::runtime_error(xml_path + ": cannot read the Cyclone DDS configuration");
  return is_loopback_only_xml(*text);
}

}  // namespace ildvs::dds
