// The typed getters every schema reads with: a good value, a wrong type, an out-of-range value, each error
// naming file:line: key; paths relative to the file; enumerations read and printed from one table; where the
// configuration directory is.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "config/config_location.hpp"
#include "config/yaml_config.hpp"
#include "config/yaml_print.hpp"
#include "error_message.hpp"

namespace ildvs::config {
namespace {

namespace fs = std::filesystem;

Node parse(const std::string& text) {
  return Node::parse(text, "/etc/ildvs/t.yaml");
}

// The message of the ConfigError `read` throws.
template <typename F>
std::string error_of(F read) {
  return test::error_message<ConfigError>(read);
}

TEST(ConfigGetters, IntegerInRange) {
  const Node n = parse("a:\n  count: 7\n  word: seven\n  real: 7.5\n  big: 700\n");
  const Node a = n.child("a");
  EXPECT_EQ(a.integer("count", 1, 10), 7);
  EXPECT_EQ(a.integer_or("missing", 3, 1, 10), 3);
  EXPECT_EQ(a.integer_or("count", 3, 1, 10), 7);
  EXPECT_EQ(error_of([&] { a.integer("word", 1, 10); }),
            "/etc/ildvs/t.yaml:3: a.word: expected an integer, got 'seven'");
  EXPECT_EQ(error_of([&] { a.integer("real", 1, 10); }),
            "/etc/ildvs/t.yaml:4: a.real: expected an integer, got '7.5'");
  EXPECT_EQ(error_of([&] { a.integer("big", 1, 10); }),
            "/etc/ildvs/t.yaml:5: a.big: 700 is out of range [1, 10]");
  EXPECT_EQ(error_of([&] { a.integer_or("big", 3, 1, 10); }),
            "/etc/ildvs/t.yaml:5: a.big: 700 is out of range [1, 10]");
  EXPECT_EQ(error_of([&] { a.integer("absent", 1, 10); }),
            "/etc/ildvs/t.yaml:2: a.absent: missing required key");
}

TEST(ConfigGetters, Vector3) {
  const Node n = parse("v: [1, -2.5, 3]\nshort: [1, 2]\nword: [1, x, 3]\nscalar: 4\n");
  EXPECT_EQ(n.vector3("v"), Eigen::Vector3d(1, -2.5, 3));
  EXPECT_EQ(error_of([&] { n.vector3("short"); }),
            "/etc/ildvs/t.yaml:2: short: expected a list of 3 numbers");
  EXPECT_EQ(error_of([&] { n.vector3("word"); }), "/etc/ildvs/t.yaml:3: word: element 1 is not a number");
  EXPECT_EQ(error_of([&] { n.vector3("scalar"); }),
            "/etc/ildvs/t.yaml:4: scalar: expected a list of 3 numbers");
}

TEST(ConfigGetters, UnitQuaternionAndPose) {
  const Node n = parse(
      "q: [0.0, 1.0, 0.0, 0.0]\n"
      "long: [1, 1, 0, 0]\n"
      "pose:\n"
      "  position_m: [0.1, 0.2, 0.3]\n"
      "  quaternion_wxyz: [0.7071067811865476, 0, 0, 0.7071067811865476]\n"
      "bad_pose: {position_m: [0, 0, 0], quaternion_wxyz: [2, 0, 0, 0]}\n"
      "no_position: {quaternion_wxyz: [1, 0, 0, 0]}\n");
  const Eigen::Quaterniond q = n.unit_quaternion("q");
  EXPECT_EQ(q.coeffs(), Eigen::Quaterniond(0, 1, 0, 0).coeffs());
  EXPECT_EQ(error_of([&] { n.unit_quaternion("long"); }),
            "/etc/ildvs/t.yaml:2: long: quaternion (w, x, y, z) must have unit norm");
  const Pose p = n.pose("pose");
  EXPECT_EQ(p.position, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_NEAR(p.orientation.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))),
              0.0, 1e-12);
  EXPECT_NEAR(p.orientation.norm(), 1.0, 1e-15);
  EXPECT_EQ(error_of([&] { n.pose("bad_pose"); }),
            "/etc/ildvs/t.yaml:6: bad_pose.quaternion_wxyz: quaternion (w, x, y, z) must have unit norm");
  EXPECT_EQ(error_of([&] { n.pose("no_position"); }),
            "/etc/ildvs/t.yaml:7: no_position.position_m: missing required key");
  EXPECT_EQ(error_of([&] { n.pose("q"); }), "/etc/ildvs/t.yaml:1: q: expected a map");
}

TEST(ConfigGetters, PathsAreRelativeToTheFileOrTheGivenFolder) {
  const Node n =
      parse("model: models/m.node\nabsolute: /opt/x.xml\nnone: \"\"\nup: ../dds.yaml\nnumber: [1]\n");
  EXPECT_EQ(n.path("model"), "/etc/ildvs/models/m.node");
  EXPECT_EQ(n.path("absolute"), "/opt/x.xml");
  EXPECT_EQ(n.path("none"), "");
  EXPECT_EQ(n.path("up"), "/etc/dds.yaml");
  EXPECT_EQ(n.path_or("missing", "dds.yaml"), "/etc/ildvs/dds.yaml");
  EXPECT_EQ(n.resolve("sim/cup.yaml"), "/etc/ildvs/sim/cup.yaml");
  EXPECT_EQ(error_of([&] { n.path("number"); }), "/etc/ildvs/t.yaml:5: number: expected a string");
  const Node elsewhere = Node::parse("model: m.node\n", "perception.yaml", "/srv/run");
  EXPECT_EQ(elsewhere.path("model"), "/srv/run/m.node");
}

enum class Colour { red, green };
constexpr names::EnumName<Colour> kColours[] = {{Colour::red, "red"}, {Colour::green, "green"}};

TEST(ConfigGetters, EnumerationsAreReadAndPrintedFromOneTable) {
  const Node n = parse("colour: green\nother: blue\nnumber: 3\n");
  EXPECT_EQ(n.enumeration("colour", kColours), Colour::green);
  EXPECT_EQ(n.enumeration_or("missing", Colour::red, kColours), Colour::red);
  EXPECT_EQ(error_of([&] { n.enumeration("other", kColours); }),
            "/etc/ildvs/t.yaml:2: other: 'blue' is not one of red, green");
  EXPECT_EQ(error_of([&] { n.enumeration("number", kColours); }),
            "/etc/ildvs/t.yaml:3: number: '3' is not one of red, green");
  EXPECT_EQ(name_of(Colour::green, kColours), "green");
  EXPECT_EQ(value_of("red", kColours), Colour::red);
  EXPECT_EQ(value_of("blue", kColours), std::nullopt);
}

TEST(ConfigPrint, ListsAndPosesReadBackTheSame) {
  const Pose pose{{0.07343300082, -0.0283112201, -0.08447394813},
                  Eigen::Quaterniond(0.7074357223, 0.01556599753, -0.01733523247, 0.7063935789).normalized()};
  YAML::Emitter out;
  start_config_text(out);
  out << YAML::BeginMap;
  emit_pose(out, "ee_T_cam", pose);
  out << YAML::Key << "v" << YAML::Value << YAML::Flow << as_list(Eigen::Vector3d(0.1, 0.2, 0.3));
  out << YAML::EndMap;
  const std::string text = config_text(out, "first line\nsecond line");
  EXPECT_EQ(text.rfind("# first line\n# second line\nee_T_cam:\n", 0), 0u) << text;
  EXPECT_NE(text.find("v: [0.1, 0.2, 0.3]\n"), std::string::npos) << text;
  const Node n = Node::parse(text, "printed.yaml");
  const Pose back = n.pose("ee_T_cam");
  EXPECT_EQ(back.position, pose.position);
  EXPECT_NEAR(back.orientation.angularDistance(pose.orientation), 0.0, 1e-14);
  EXPECT_EQ(n.vector3("v"), Eigen::Vector3d(0.1, 0.2, 0.3));
  n.reject_unknown_keys();
}

class TempTree {
 public:
  TempTree()
      : root_(fs::temp_directory_path() /
              ("ildvs-config-location-" + std::to_string(std::random_device{}()))) {
    fs::create_directories(root_);
  }
  ~TempTree() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  const fs::path& root() const { return root_; }

 private:
  fs::path root_;
};

TEST(ConfigLocation, ABinaryInsideABuildTreeFindsItsSourceTreeAndOthersDoNot) {
  TempTree t;
  fs::create_directories(t.root() / "src/config");
  fs::create_directories(t.root() / "build/tools/sub");
  std::ofstream(t.root() / "build/CMakeCache.txt")
      << "# cache\nCMAKE_BUILD_TYPE:STRING=RelWithDebInfo\nildvs_SOURCE_DIR:STATIC="
      << (t.root() / "src").string() << "\n";
  EXPECT_EQ(source_tree_of((t.root() / "build/tools/sub/ildvs").string()), (t.root() / "src").string());
  EXPECT_EQ(source_tree_of((t.root() / "build/ildvs-controld").string()), (t.root() / "src").string());
  fs::create_directories(t.root() / "usr/bin");
  EXPECT_EQ(source_tree_of((t.root() / "usr/bin/ildvs").string()), "");
  // A CMake build tree of another project says nothing about ildvs.
  fs::create_directories(t.root() / "other/bin");
  std::ofstream(t.root() / "other/CMakeCache.txt") << "other_SOURCE_DIR:STATIC=/somewhere\n";
  EXPECT_EQ(source_tree_of((t.root() / "other/bin/tool").string()), "");
}

TEST(ConfigLocation, ThisTestRunsFromTheBuildTreeSoItsConfigIsTheCheckouts) {
  EXPECT_EQ(fs::path(self_executable("")).filename(), "test_config");
  EXPECT_EQ(fs::path(config_dir()), fs::path(ILDVS_TEST_CONFIG_DIR));
  EXPECT_EQ(installed_config_dir(), ILDVS_INSTALLED_CONFIG_DIR);
}

}  // namespace
}  // namespace ildvs::config
