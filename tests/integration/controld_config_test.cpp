// ildvs-controld as a real process on bad configuration: every case exits 2 and names the key (and line).
#include <gtest/gtest.h>

#include "controld_harness.hpp"

namespace ildvs::test {
namespace {

struct Outcome {
  int exit_code = -1;
  std::string stderr_text;
  std::string stdout_text;
};

Outcome check_config(const std::string& name, const std::function<void(ConfigFiles&)>& edit,
                     const std::function<void(const std::string&)>& corrupt_text = {}) {
  TempDir dir("config-" + name);
  ConfigFiles files(dir, 1);
  edit(files);
  const std::string path = files.write();
  if (corrupt_text) corrupt_text(path);
  const RunResult r = run({ILDVS_CONTROLD, "--config", path, "--check"}, 30s);
  return {r.exit_code, r.err, r.out};
}

// `edit` makes a configuration --check refuses: exit 2 and `message` in its stderr. The outcome, for more
// checks.
Outcome expect_refused(const std::string& name, const std::function<void(ConfigFiles&)>& edit,
                       const std::string& message) {
  SCOPED_TRACE(name);
  Outcome r = check_config(name, edit);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find(message), std::string::npos) << r.stderr_text;
  return r;
}

// The same for a configuration with `key` set to `value`.
Outcome expect_refused(const std::string& name, const std::string& key, const std::string& value,
                       const std::string& message) {
  return expect_refused(
      name, [&](ConfigFiles& f) { f.set(key, value); }, message);
}

// --print-config of `files`, then of what it printed: the same but for the comment line naming the source.
// `printed`: the first. Call it inside ASSERT_NO_FATAL_FAILURE.
void expect_reads_back(TempDir& dir, ConfigFiles& files, std::string& printed) {
  const RunResult first = run({ILDVS_CONTROLD, "--config", files.write(), "--print-config"}, 30s);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  printed = first.out;
  std::ofstream(dir.file("effective.yaml")) << printed;
  const RunResult second =
      run({ILDVS_CONTROLD, "--config", dir.file("effective.yaml"), "--print-config"}, 30s);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const auto body = [](const std::string& text) { return text.substr(text.find('\n')); };
  EXPECT_EQ(body(second.out), body(printed));
}

TEST(ControldConfig, ShippedConfigIsValidAndItsEffectiveConfigReadsBackTheSame) {
  TempDir dir("config-roundtrip");
  ConfigFiles files(dir, 1);
  std::string effective;
  ASSERT_NO_FATAL_FAILURE(expect_reads_back(dir, files, effective));
  EXPECT_NE(effective.find("rate_hz: 1000"), std::string::npos);
  EXPECT_NE(effective.find("hold_decel_s: 0.5"), std::string::npos);
  EXPECT_NE(effective.find("auto_resume: false"), std::string::npos);  // defaults are printed, not hidden
}

TEST(ControldConfig, ARobotBusSectionReadsBackTheSame) {
  TempDir dir("config-bus");
  ConfigFiles files(dir, 1);
  files.set("bus",
            "{backend: udp, udp: {local_port: 47300, peer_port: 47301}, protocol: joint, can_fd: true,"
            " data_bitrate: 5000000}");
  std::string printed;
  ASSERT_NO_FATAL_FAILURE(expect_reads_back(dir, files, printed));
  EXPECT_NE(printed.find("protocol: joint"), std::string::npos) << printed;
  EXPECT_NE(printed.find("node_ids: [1, 2, 3, 4, 5, 6, 7]"), std::string::npos) << printed;  // defaults shown
}

TEST(ControldConfig, ATablePlaneDepthTakesAHeightBelowTheBaseAndReadsBackTheSame) {
  TempDir dir("config-plane");
  ConfigFiles files(dir, 1);
  files.set("camera.depth", "{mode: table_plane, value_m: -0.25}");
  std::string printed;
  ASSERT_NO_FATAL_FAILURE(expect_reads_back(dir, files, printed));
  EXPECT_NE(printed.find("mode: table_plane"), std::string::npos) << printed;
  EXPECT_NE(printed.find("value_m: -0.25"), std::string::npos) << printed;
  // A length stays a length: the same value under object_size is refused, naming the key.
  expect_refused("size", "camera.depth", "{mode: object_size, value_m: -0.25}",
                 "camera.depth.value_m: -0.25 is out of range");
}

TEST(ControldConfig, ABusThatCannotCarryTheCycleExits2WithTheNumbers) {
  // Seven CiA 402 drives on classic CAN at 1 kHz: commands, SYNC and feedback do not fit in 1 ms
  // (docs/design.md §4.2).
  const auto r =
      expect_refused("bus-load", "bus", "{backend: udp, protocol: joint}",
                     "bus: the bus cannot carry this configuration: joint mode, 7 drives, classic CAN");
  EXPECT_NE(r.stderr_text.find("% load, limit 90 %"), std::string::npos) << r.stderr_text;
}

TEST(ControldConfig, UnknownKeyExits2NamingIt) {
  const auto r = expect_refused("unknown", "features.timeout_ms", "100", "features.timeout_ms: unknown key");
  EXPECT_NE(r.stderr_text.find("controld.yaml:"), std::string::npos) << r.stderr_text;  // file:line
}

TEST(ControldConfig, WrongTypeExits2NamingTheKey) {
  expect_refused("type", "limits.linear.velocity_m_s", "fast",
                 "limits.linear.velocity_m_s: expected a number, got 'fast'");
}

TEST(ControldConfig, NegativeRateExits2NamingTheKey) {
  expect_refused("rate", "loop.rate_hz", "-1000", "loop.rate_hz: -1000 is out of range");
}

TEST(ControldConfig, InconsistentLimitsExit2NamingTheKey) {
  const struct {
    const char *name, *key, *value, *message;
  } cases[] = {
      {"stop", "limits.hold_decel_s", "0.1",
       "limits.hold_decel_s: 0.1 s is shorter than the worst-case stop time"},
      {"box", "limits.workspace.max_m", "[0.1, 0.5, 0.8]",
       "limits.workspace.max_m: element 0 must be greater than min_m"},
      {"axis", "limits.angular.velocity_axis_rad_s", "[0.5, 0.9, 0.5]",
       "limits.angular.velocity_axis_rad_s: element 1 (0.9) exceeds velocity_rad_s"},
      {"law", "control.e1_px", "10", "control.e1_px: must be greater than e0_px"},
  };
  for (const auto& c : cases)
    expect_refused(c.name, c.key, c.value, c.message);
}

TEST(ControldConfig, MissingModelFileExits2NamingTheKey) {
  expect_refused(
      "model",
      [](ConfigFiles& f) {
        f.set("node.model_file", "no-such-model.node");
        f.set("control.scheme", "ildvs");
      },
      "node.model_file: no such file");
  expect_refused("model-none", "control.scheme", "ildvs",
                 "control.scheme: scheme ildvs needs node.model_file");
}

TEST(ControldConfig, CorruptModelFileExits2WithTheLoadersReason) {
  const auto r = check_config(
      "model-corrupt", [](ConfigFiles& f) { f.set("node.model_file", "corrupt.node"); },
      [](const std::string& config_path) {
        std::ofstream(std::filesystem::path(config_path).parent_path() / "corrupt.node") << "not a model";
      });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("node.model_file:"), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("magic"), std::string::npos) << r.stderr_text;
}

TEST(ControldConfig, CheckValidatesSilentlyAndPrintConfigPrintsTheSameWithOrWithoutIt) {
  TempDir dir("config-cli");
  const std::string path = ConfigFiles(dir, 1).write();
  const auto with = [&path](std::vector<std::string> flags) {
    flags.insert(flags.begin(), {ILDVS_CONTROLD, "--config", path});
    const RunResult r = run(flags, 30s);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out;
  };
  EXPECT_EQ(with({"--check"}), "");
  const std::string printed = with({"--print-config"});
  EXPECT_EQ(printed.rfind("# effective configuration of ildvs-controld, from ", 0), 0u) << printed;
  EXPECT_EQ(with({"--check", "--print-config"}), printed);
}

TEST(ControldConfig, TheDeprecatedCheckConfigIsCheckPlusPrintConfig) {
  TempDir dir("config-alias");
  ConfigFiles files(dir, 1);
  const std::string path = files.write();
  const RunResult alias = run({ILDVS_CONTROLD, "--check-config", path}, 30s);
  ASSERT_EQ(alias.exit_code, 0) << alias.err;
  EXPECT_NE(alias.err.find("--check-config FILE is deprecated: use --config FILE --check --print-config"),
            std::string::npos)
      << alias.err;
  const RunResult current = run({ILDVS_CONTROLD, "--config", path, "--check", "--print-config"}, 30s);
  ASSERT_EQ(current.exit_code, 0) << current.err;
  EXPECT_EQ(alias.out, current.out);
  files.set("loop.rate_hz", "-1000");
  const RunResult bad = run({ILDVS_CONTROLD, "--check-config", files.write()}, 30s);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("loop.rate_hz: -1000 is out of range"), std::string::npos) << bad.err;
}

TEST(ControldConfig, HelpDocumentsTheOneCliOfBothProcesses) {
  const RunResult help = run({ILDVS_CONTROLD, "--help"}, 30s);
  ASSERT_EQ(help.exit_code, 0) << help.err;
  for (const char* option : {"--check ", "--print-config", "--check-config", "--config"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option << " in\n" << help.out;
  EXPECT_NE(help.out.find("deprecated"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("the same on ildvs-perception"), std::string::npos) << help.out;
}

TEST(ControldConfig, BadArgumentsExit2) {
  TempDir dir("config-args");
  EXPECT_EQ(run({ILDVS_CONTROLD, "--no-such-option"}, 30s).exit_code, 2);
  const RunResult missing = run({ILDVS_CONTROLD, "--config", dir.file("absent.yaml")}, 30s);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("cannot open file"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace ildvs::test
