// The ROS 2 package (shared/dds/ros2/ildvs_msgs/msg/*.msg) mirrors the IDL (shared/dds/idl/ildvs_msgs.idl)
// field for field and constant for constant, and the layout tables used for JSON match the IDL. A drift in
// any of the three fails here, naming the struct and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "dds/layout.hpp"

namespace ildvs::dds {
namespace {

struct Field {
  std::string type;  // IDL spelling: "uint64", "double", "string<63>", "TimingStats_"
  std::string name;
  std::size_t count = 0;  // array length, 0 for a scalar
  bool operator==(const Field&) const = default;
};
struct Constant {
  std::string type, name, value;
  bool operator==(const Constant&) const = default;
};
struct Schema {
  std::map<std::string, std::vector<Field>> structs;       // "Status_" -> fields in order
  std::map<std::string, std::vector<Constant>> constants;  // "Status_" -> constants in order
};

std::ostream& operator<<(std::ostream& o, const Field& f) {
  return o << f.type << " " << f.name << (f.count ? "[" + std::to_string(f.count) + "]" : "");
}
std::ostream& operator<<(std::ostream& o, const Constant& c) {
  return o << c.type << " " << c.name << "=" << c.value;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in) << "cannot read " << p;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string strip_comments(const std::string& text, const std::string& marker) {
  std::stringstream in(text), out;
  std::string line;
  while (std::getline(in, line))
    out << line.substr(0, line.find(marker)) << "\n";
  return out.str();
}

// The IDL subset ildvs uses: modules, "<Name>_Constants" modules of consts, @final structs of scalar, bounded
// string, fixed array and nested struct members.
Schema parse_idl(const std::string& text) {
  Schema s;
  const std::string code = strip_comments(text, "//");
  const std::regex constants_re(R"(module\s+(\w+)_Constants\s*\{([^}]*)\})");
  const std::regex const_re(R"(const\s+(\w+)\s+(\w+)\s*=\s*([^;]+);)");
  for (std::sregex_iterator it(code.begin(), code.end(), constants_re), end; it != end; ++it) {
    const std::string body = (*it)[2];
    auto& list = s.constants[(*it)[1].str() + "_"];
    for (std::sregex_iterator c(body.begin(), body.end(), const_re); c != end; ++c) {
      list.push_back({(*c)[1], (*c)[2], std::regex_replace((*c)[3].str(), std::regex(R"(\s)"), "")});
    }
  }
  const std::regex struct_re(R"(struct\s+(\w+)\s*\{([^}]*)\})");
  const std::regex member_re(R"(((?:string<\d+>)|\w+)\s+(\w+)\s*(?:\[(\d+)\])?\s*;)");
  for (std::sregex_iterator it(code.begin(), code.end(), struct_re), end; it != end; ++it) {
    const std::string body = (*it)[2];
    auto& fields = s.structs[(*it)[1]];
    for (std::sregex_iterator m(body.begin(), body.end(), member_re); m != end; ++m) {
      fields.push_back({(*m)[1], (*m)[2], (*m)[3].matched ? std::stoul((*m)[3]) : 0});
    }
  }
  return s;
}

// A ROS 2 .msg type in its IDL spelling.
std::string idl_spelling(const std::string& msg_type) {
  static const std::map<std::string, std::string> builtin{
      {"bool", "boolean"},  {"float64", "double"}, {"uint8", "uint8"},  {"int32", "int32"},
      {"uint32", "uint32"}, {"int64", "int64"},    {"uint64", "uint64"}};
  if (auto it = builtin.find(msg_type); it != builtin.end()) return it->second;
  std::smatch m;
  if (std::regex_match(msg_type, m, std::regex(R"(string<=(\d+))"))) return "string<" + m[1].str() + ">";
  if (std::regex_match(msg_type, std::regex(R"([A-Z]\w*)")))
    return msg_type + "_";  // a message of this package
  return "unsupported:" + msg_type;
}

void parse_msg(const std::string& struct_name, const std::string& text, Schema& s) {
  auto& fields = s.structs[struct_name];
  auto& constants = s.constants[struct_name];
  std::stringstream in(strip_comments(text, "#"));
  std::string line;
  const std::regex const_re(R"(\s*(\S+)\s+([A-Z0-9_]+)\s*=\s*(\S+)\s*)");
  const std::regex field_re(R"(\s*([\w<=]+?)(?:\[(\d+)\])?\s+(\w+)\s*)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (std::regex_match(line, m, const_re)) {
      constants.push_back({idl_spelling(m[1]), m[2], m[3]});
    } else if (std::regex_match(line, m, field_re)) {
      fields.push_back({idl_spelling(m[1]), m[3], m[2].matched ? std::stoul(m[2]) : 0});
    } else {
      ADD_FAILURE() << struct_name << ".msg: cannot parse line '" << line << "'";
    }
  }
}

Schema parse_msg_package(const std::filesystem::path& dir) {
  Schema s;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".msg")
      parse_msg(entry.path().stem().string() + "_", read(entry.path()), s);
  }
  return s;
}

Schema from_layouts() {
  Schema s;
  for (const StructLayout* l :
       {&features_layout(), &command_layout(), &timing_stats_layout(), &status_layout()}) {
    auto& fields = s.structs[std::string(l->name)];
    for (const auto& f : l->fields)
      fields.push_back({idl_type(f), std::string(f.name), f.is_array ? f.count : 0});
  }
  return s;
}

// Differences between two schemas, one line each; empty when equal.
std::vector<std::string> differences(const Schema& a, const std::string& a_name, const Schema& b,
                                     const std::string& b_name, bool with_constants) {
  std::vector<std::string> out;
  auto text = [](const auto& v) {
    std::stringstream s;
    s << v;
    return s.str();
  };
  for (const auto& [name, fields] : a.structs) {
    const auto it = b.structs.find(name);
    if (it == b.structs.end()) {
      out.push_back(name + ": in " + a_name + " only");
      continue;
    }
    const auto& other = it->second;
    for (std::size_t i = 0; i < std::max(fields.size(), other.size()); ++i) {
      const std::string fa = i < fields.size() ? text(fields[i]) : "(none)";
      const std::string fb = i < other.size() ? text(other[i]) : "(none)";
      if (fa != fb)
        out.push_back(name + " field " + std::to_string(i + 1) + ": " + a_name + " '" + fa + "', " + b_name +
                      " '" + fb + "'");
    }
  }
  for (const auto& [name, fields] : b.structs) {
    if (!a.structs.count(name)) out.push_back(name + ": in " + b_name + " only");
  }
  if (with_constants) {
    auto non_empty = [](const Schema& s) {
      std::map<std::string, std::vector<Constant>> m;
      for (const auto& [k, v] : s.constants) {
        if (!v.empty()) m[k] = v;
      }
      return m;
    };
    const auto ca = non_empty(a), cb = non_empty(b);
    for (const auto& [name, list] : ca) {
      const auto it = cb.find(name);
      const std::vector<Constant> other = it == cb.end() ? std::vector<Constant>{} : it->second;
      for (std::size_t i = 0; i < std::max(list.size(), other.size()); ++i) {
        const std::string x = i < list.size() ? text(list[i]) : "(none)";
        const std::string y = i < other.size() ? text(other[i]) : "(none)";
        if (x != y)
          out.push_back(name + " constant " + std::to_string(i + 1) + ": " + a_name + " '" + x + "', " +
                        b_name + " '" + y + "'");
      }
    }
    for (const auto& [name, list] : cb) {
      if (!ca.count(name)) out.push_back(name + " constants: in " + b_name + " only");
    }
  }
  return out;
}

const std::filesystem::path kRoot = ILDVS_SOURCE_DIR;

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines)
    s += "  " + l + "\n";
  return s;
}

TEST(DdsSchema, IdlParsesIntoTheFourStructs) {
  const Schema idl = parse_idl(read(kRoot / "shared/dds/idl/ildvs_msgs.idl"));
  ASSERT_EQ(idl.structs.size(), 4u);
  EXPECT_EQ(idl.structs.at("Features_").size(), 16u);
  EXPECT_EQ(idl.structs.at("Command_").size(), 6u);
  EXPECT_EQ(idl.structs.at("Status_").front(), (Field{"uint64", "seq", 0}));
  EXPECT_EQ(idl.structs.at("Status_").at(27), (Field{"TimingStats_", "period", 0}));
  EXPECT_EQ(idl.constants.at("Status_").at(0), (Constant{"uint8", "STATE_IDLE", "0"}));
}

TEST(DdsSchema, Ros2PackageMirrorsTheIdl) {
  const Schema idl = parse_idl(read(kRoot / "shared/dds/idl/ildvs_msgs.idl"));
  const Schema ros = parse_msg_package(kRoot / "shared/dds/ros2/ildvs_msgs/msg");
  const auto diff = differences(idl, "IDL", ros, "ROS 2 .msg", true);
  EXPECT_TRUE(diff.empty()) << "ildvs_msgs.idl and the ROS 2 package differ:\n" << joined(diff);
}

TEST(DdsSchema, LayoutTablesMatchTheIdl) {
  const Schema idl = parse_idl(read(kRoot / "shared/dds/idl/ildvs_msgs.idl"));
  const auto diff = differences(idl, "IDL", from_layouts(), "layout.cpp", false);
  EXPECT_TRUE(diff.empty()) << "ildvs_msgs.idl and shared/dds/layout.cpp differ:\n" << joined(diff);
}

TEST(DdsSchema, ComparisonCatchesADriftedField) {
  // The comparison itself must see a renamed field, a changed bound, a changed constant and a missing field.
  const std::string idl_text = read(kRoot / "shared/dds/idl/ildvs_msgs.idl");
  const Schema idl = parse_idl(idl_text);
  Schema ros = parse_msg_package(kRoot / "shared/dds/ros2/ildvs_msgs/msg");
  ros.structs["Command_"][3].name = "action";
  ros.structs["Features_"][7].type = "string<64>";
  ros.constants["Status_"][0].value = "7";
  ros.structs["Status_"].pop_back();
  const auto diff = differences(idl, "IDL", ros, "ROS", true);
  ASSERT_EQ(diff.size(), 4u) << joined(diff);
  EXPECT_EQ(diff[0], "Command_ field 4: IDL 'string<31> verb', ROS 'string<31> action'");
  EXPECT_EQ(diff[1], "Features_ field 8: IDL 'string<63> class_label', ROS 'string<64> class_label'");
  EXPECT_EQ(diff[2], "Status_ field " + std::to_string(idl.structs.at("Status_").size()) +
                         ": IDL 'string<255> ack_reason', ROS '(none)'");
  EXPECT_EQ(diff[3], "Status_ constant 1: IDL 'uint8 STATE_IDLE=0', ROS 'uint8 STATE_IDLE=7'");
}

}  // namespace
}  // namespace ildvs::dds
