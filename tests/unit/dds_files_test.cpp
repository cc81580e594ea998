// The pure parts behind `ildvs topic`: rate statistics with sequence gaps, the recording format, and the DDS
// settings schema, each with the errors an operator would see.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "dds/rate_stats.hpp"
#include "dds/record_file.hpp"
#include "dds/settings.hpp"
#include "error_message.hpp"

namespace ildvs::dds {
namespace {

TEST(RateMonitor, RateJitterAndGapsFromArrivalsAndSequenceNumbers) {
  RateMonitor m(100);
  // Periods alternate 9 ms and 11 ms: mean 10 ms (100 Hz), standard deviation 1 ms.
  std::int64_t t = 0;
  std::uint64_t seq = 1;
  for (int i = 0; i < 21; ++i) {
    m.add(t, seq);
    t += i % 2 ? 11'000'000 : 9'000'000;
    seq += (i == 5) ? 4 : (i == 12) ? 2 : 1;  // skips 3 numbers, then 1
  }
  const RateReport r = m.report();
  EXPECT_EQ(r.samples, 21u);
  EXPECT_EQ(r.total_samples, 21u);
  EXPECT_NEAR(r.mean_period_ms, 10.0, 1e-9);
  EXPECT_NEAR(r.rate_hz, 100.0, 1e-9);
  EXPECT_NEAR(r.jitter_ms, 1.0, 1e-9);
  EXPECT_NEAR(r.min_period_ms, 9.0, 1e-9);
  EXPECT_NEAR(r.max_period_ms, 11.0, 1e-9);
  EXPECT_EQ(r.gaps, 2u);
  EXPECT_EQ(r.missing, 4u);
  EXPECT_EQ(r.out_of_order, 0u);
}

TEST(RateMonitor, WindowForgetsOldPeriodsButNotGaps) {
  RateMonitor m(10);
  std::int64_t t = 0;
  for (std::uint64_t s = 1; s <= 5; ++s)
    m.add(t += 100'000'000, s);  // 10 Hz
  m.add(t += 100'000'000, 8);    // gap: 6, 7
  for (std::uint64_t s = 9; s <= 30; ++s)
    m.add(t += 10'000'000, s);  // then 100 Hz
  const RateReport r = m.report();
  EXPECT_EQ(r.samples, 11u);  // window + 1 arrivals
  EXPECT_NEAR(r.rate_hz, 100.0, 1e-6);
  EXPECT_EQ(r.gaps, 1u);
  EXPECT_EQ(r.missing, 2u);
}

TEST(RateMonitor, RepeatedAndRestartedSequencesAreOutOfOrder) {
  RateMonitor m;
  m.add(0, 5);
  m.add(1, 5);
  m.add(2, 1);
  m.add(3, 2);
  const RateReport r = m.report();
  EXPECT_EQ(r.out_of_order, 2u);
  EXPECT_EQ(r.gaps, 0u);
  EXPECT_EQ(RateMonitor().report().rate_hz, 0.0);  // no samples: zero, not NaN
  EXPECT_NE(format_report(r).find("out of order 2"), std::string::npos) << format_report(r);
}

std::string header() {
  return record_header_line({&topic_spec(TopicId::features), &topic_spec(TopicId::status)}, 7);
}

std::string entry(std::int64_t t, TopicId id, std::uint64_t seq) {
  std::vector<unsigned char> sample(topic_spec(id).layout->size, 0);
  std::memcpy(sample.data(), &seq, sizeof seq);  // seq is the first member of every type
  return record_entry_line(t, topic_spec(id), 100 + t, sample.data());
}

TEST(RecordFile, RoundTripsEntriesInOrder) {
  const std::string text = header() + "\n" + entry(0, TopicId::features, 1) + "\n" +
                           entry(5'000'000, TopicId::status, 9) + "\n\n" +
                           entry(5'000'000, TopicId::features, 2) + "\n";
  const Recording r = parse_recording(text, "rec.jsonl");
  ASSERT_EQ(r.topics.size(), 2u);
  EXPECT_EQ(r.topics[1]->id, TopicId::status);
  EXPECT_EQ(r.started_realtime_ns, 7);
  ASSERT_EQ(r.entries.size(), 3u);
  EXPECT_EQ(r.entries[1].topic->id, TopicId::status);
  EXPECT_EQ(r.entries[1].t_ns, 5'000'000);
  EXPECT_EQ(r.entries[1].source_stamp_ns, 5'000'100);
  std::uint64_t seq = 0;
  std::memcpy(&seq, r.entries[2].sample.data(), sizeof seq);
  EXPECT_EQ(seq, 2u);
}

std::string parse_error(const std::string& text) {
  return test::error_message<RecordError>([&] { parse_recording(text, "rec.jsonl"); });
}

// A recorder killed mid-write leaves an unterminated last line: skipped and reported, everything before kept.
// A broken line that was terminated is damage, not a torn tail, and stays an error.
TEST(RecordFile, ATornLastLineIsSkippedAndReported) {
  const std::string whole = header() + "\n" + entry(0, TopicId::features, 1) + "\n";
  const std::string next = entry(5'000'000, TopicId::features, 2);
  const Recording r = parse_recording(whole + next.substr(0, next.size() / 2), "rec.jsonl");
  ASSERT_EQ(r.entries.size(), 1u);
  EXPECT_EQ(r.torn_line, 3u);
  EXPECT_EQ(parse_recording(whole, "rec.jsonl").torn_line, 0u);
  EXPECT_NE(parse_error(whole + next.substr(0, next.size() / 2) + "\n").find("rec.jsonl:3: not JSON"),
            std::string::npos);
  EXPECT_NE(parse_error(header().substr(0, 20)).find("rec.jsonl:1: not JSON"), std::string::npos);
}

TEST(RecordFile, ErrorsNameTheLineAndTheProblem) {
  EXPECT_EQ(parse_error(""), "rec.jsonl:0: empty file: not an ildvs recording");
  EXPECT_EQ(parse_error(entry(0, TopicId::features, 1)),
            "rec.jsonl:1: not an ildvs recording (no header line)");
  EXPECT_EQ(parse_error(R"({"format":"ildvs-record","version":2,"topics":[],"started_realtime_ns":0})"),
            "rec.jsonl:1: version 2 is not supported (expected 1)");
  EXPECT_EQ(
      parse_error(
          R"({"format":"ildvs-record","version":1,"topics":["rt/ildvs/pose"],"started_realtime_ns":0})"),
      "rec.jsonl:1: topics: unknown topic \"rt/ildvs/pose\"");
  EXPECT_EQ(
      parse_error(header() + "\n" + entry(10, TopicId::features, 1) + "\n" + entry(9, TopicId::features, 2)),
      "rec.jsonl:3: t_ns 9 goes back in time (previous 10)");
  EXPECT_EQ(parse_error(header() + "\n{\"t_ns\":0,\"topic\":\"rt/ildvs/features\",\"source_stamp_ns\":0}"),
            "rec.jsonl:2: sample: missing");
  std::string bad = entry(0, TopicId::status, 1);
  bad.replace(bad.find("\"alpha\":0.0"), 11, "\"alpha\":[]");
  EXPECT_EQ(parse_error(header() + "\n" + bad),
            "rec.jsonl:2: sample.alpha: expects a number (or \"nan\", \"inf\", \"-inf\"), got array");
  // (terminated: an unterminated last line is a torn tail, skipped; see ATornLastLineIsSkippedAndReported)
  EXPECT_EQ(parse_error(header() + "\n{\"t_ns\":\n").rfind("rec.jsonl:2: not JSON:", 0), 0u);
}

TEST(RecordFile, RestampMovesFeatureAndStatusStampsButNotCommands) {
  Recording r;
  auto add = [&](TopicId id, std::int64_t stamp, std::int64_t capture) {
    RecordEntry e;
    e.topic = &topic_spec(id);
    e.sample.assign(e.topic->layout->size, 0);
    const FieldLayout* s = e.topic->layout->find("stamp_ns");
    std::memcpy(e.sample.data() + s->offset, &stamp, sizeof stamp);
    if (const FieldLayout* c = e.topic->layout->find("capture_mono_ns")) {
      std::memcpy(e.sample.data() + c->offset, &capture, sizeof capture);
    }
    r.entries.push_back(e);
  };
  add(TopicId::features, 1'000, 500);
  add(TopicId::command, 1'100, 0);
  add(TopicId::status, 1'200, 0);
  add(TopicId::features, 1'300, 800);
  restamp(r, 9'000'000, 70'000);
  auto value = [&](std::size_t i, const char* name) {
    std::int64_t v = 0;
    std::memcpy(&v, r.entries[i].sample.data() + r.entries[i].topic->layout->find(name)->offset, sizeof v);
    return v;
  };
  EXPECT_EQ(value(0, "stamp_ns"), 9'000'000);
  EXPECT_EQ(value(0, "capture_mono_ns"), 70'000);
  EXPECT_EQ(value(1, "stamp_ns"), 1'100);  // the command keeps its (stale) stamp
  EXPECT_EQ(value(2, "stamp_ns"), 9'000'200);
  EXPECT_EQ(value(3, "stamp_ns"), 9'000'300);
  EXPECT_EQ(value(3, "capture_mono_ns"), 70'300);
}

class SettingsFile : public ::testing::Test {
 protected:
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ildvs-settings-" + std::to_string(getpid()));
  void SetUp() override {
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "cyclone.xml")
        << "<CycloneDDS><Domain><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces></General>"
           "</Domain></CycloneDDS>\n";
    std::ofstream(dir / "network.xml")
        << "<CycloneDDS><Domain><General><Interfaces><NetworkInterface name=\"eth0\"/></Interfaces></General>"
           "</Domain></CycloneDDS>\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string write(const std::string& yaml) {
    std::ofstream(dir / "dds.yaml") << yaml;
    return (dir / "dds.yaml").string();
  }
  std::string error(const std::string& yaml) {
    return test::error_message<config::ConfigError>([&] { load_settings(write(yaml)); });
  }
};

TEST_F(SettingsFile, ReadsDomainXmlRelativeToTheFileAndQos) {
  const Settings s =
      load_settings(write("domain_id: 7\ncyclone_config: cyclone.xml\nqos:\n  features_deadline_ms: 50\n"));
  EXPECT_EQ(s.domain_id, 7);
  EXPECT_EQ(s.cyclone_config, (dir / "cyclone.xml").string());
  EXPECT_EQ(s.qos.features_deadline_ns, 50'000'000);
  EXPECT_EQ(s.qos.features_lease_ns, 500'000'000);
}

TEST_F(SettingsFile, ErrorsNameFileLineAndKey) {
  const std::string file = (dir / "dds.yaml").string();
  EXPECT_EQ(error("domain_id: 233\ncyclone_config: cyclone.xml\n"),
            file + ":1: domain_id: must be in [0, 232]");
  EXPECT_EQ(error("domain_id: 1\ncyclone_config: missing.xml\n"),
            file + ":2: cyclone_config: no such file '" + (dir / "missing.xml").string() + "'");
  EXPECT_EQ(error("domain_id: 1\ncyclone_config: cyclone.xml\nqos:\n  features_deadline_ms: 0\n")
                .find(file + ":4: qos.features_deadline_ms:"),
            0u);
  EXPECT_EQ(error("domain_id: 1\ncyclone_config: cyclone.xml\ndomain: 2\n").find(file + ":3: domain:"), 0u);
}

TEST_F(SettingsFile, ANetworkedXmlWithoutSecurityIsRefusedUnlessExplicitlyAllowed) {
  const std::string file = (dir / "dds.yaml").string();
  EXPECT_EQ(error("domain_id: 1\ncyclone_config: network.xml\n")
                .find(file + ":2: cyclone_config: '" + (dir / "network.xml").string() +
                      "' reaches the network, and DDS security is off"),
            0u);
  const Settings s =
      load_settings(write("domain_id: 1\ncyclone_config: network.xml\nsecurity: {enabled: false, "
                          "allow_unsecured_network: true}\n"));
  EXPECT_FALSE(s.security.enabled);
  EXPECT_TRUE(s.security.allow_unsecured_network);
}

TEST_F(SettingsFile, SecurityDirIsRelativeToTheFileAndMustExist) {
  std::filesystem::create_directories(dir / "sec");
  const Settings s = load_settings(
      write("domain_id: 1\ncyclone_config: network.xml\nsecurity:\n  enabled: true\n  dir: sec\n"));
  EXPECT_TRUE(s.security.enabled);
  EXPECT_EQ(s.security.dir, (dir / "sec").string());
  const std::string file = (dir / "dds.yaml").string();
  EXPECT_EQ(error("domain_id: 1\ncyclone_config: cyclone.xml\nsecurity:\n  enabled: true\n  dir: nope\n")
                .find(file + ":5: security.dir: no such directory '" + (dir / "nope").string() + "'"),
            0u);
  EXPECT_EQ(error("domain_id: 1\ncyclone_config: cyclone.xml\nsecurity:\n  enabled: true\n"),
            file + ":4: security.dir: required when security is enabled");
  EXPECT_EQ(error("domain_id: 231\ncyclone_config: cyclone.xml\nsecurity: {enabled: true, dir: sec}\n"),
            file + ":1: domain_id: must be in [0, 230] with DDS security on");
  EXPECT_EQ(error("domain_id: 1\ncyclone_config: cyclone.xml\nsecurity: {enabled: false, encrypt: true}\n")
                .find(file + ":3: security.encrypt:"),
            0u);
}

TEST(Settings, RepositoryDefaultIsLoopbackOnDomainZero) {
  const Settings s = load_settings(std::string(ILDVS_TEST_CONFIG_DIR) + "/dds.yaml");
  EXPECT_EQ(s.domain_id, 0);
  EXPECT_EQ(std::filesystem::path(s.cyclone_config).filename(), "cyclonedds-loopback.xml");
  EXPECT_EQ(s.qos, QosTimings{});
}

// This test runs from the build tree, so the default is the checkout's file; the environment overrides it.
// (An installed binary defaulting to ILDVS_CONFIG_DIR is checked by the installed_system test.)
TEST(Settings, DefaultPathIsTheCheckoutsFromTheBuildTreeAndTheEnvironmentWins) {
  ::unsetenv("ILDVS_DDS_CONFIG");
  EXPECT_EQ(std::filesystem::path(default_settings_path()),
            std::filesystem::path(ILDVS_TEST_CONFIG_DIR) / "dds.yaml");
  ::setenv("ILDVS_DDS_CONFIG", "/somewhere/else.yaml", 1);
  EXPECT_EQ(default_settings_path(), "/somewhere/else.yaml");
  ::unsetenv("ILDVS_DDS_CONFIG");
}

}  // namespace
}  // namespace ildvs::dds
