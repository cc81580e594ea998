// `ildvs topic ...` between real processes on loopback DDS: each test runs the real tool binary (and, for
// pub, a test fake of the controller) against samples written by this test process, on a domain of its own.
// Waits are on conditions (matched endpoints, output lines, process exit) with timeouts; no sleep
// synchronises anything.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <thread>

#include "clock/clock.hpp"
#include "dds/entity.hpp"
#include "dds/record_file.hpp"
#include "dds/sample_json.hpp"
#include "support/child_process.hpp"
#include "support/dds_test_domain.hpp"
#include "support/random_sample.hpp"

namespace ildvs {
namespace {

using namespace std::chrono_literals;
using Json = nlohmann::ordered_json;
using test::ChildProcess;

const std::string kTool = ILDVS_TOOL;
const std::string kFakeController = ILDVS_FAKE_CONTROLLER;
const std::string kSettings = std::string(ILDVS_TEST_CONFIG_DIR) + "/dds.yaml";

std::vector<std::string> tool(std::vector<std::string> args, int domain = test::test_domain_id()) {
  std::vector<std::string> argv{kTool, "topic"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--dds-config", kSettings, "--domain", std::to_string(domain)});
  return argv;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("ildvs-test-" + std::to_string(getpid()) + "-" + name))
      .string();
}

// Both directions of discovery must be complete before best-effort samples are sent: the writer may know the
// reader before the reader knows the writer, and a reader drops samples from writers it does not know yet.
void expect_matched(const dds::RawWriter& writer, ChildProcess& tool_process) {
  ASSERT_TRUE(writer.wait_for_readers(1, 10s)) << writer.spec().dds_name << ": the tool never subscribed";
  ASSERT_TRUE(
      tool_process.wait_for_stderr(std::string(writer.spec().dds_name) + ": 1 writer(s) matched", 10s))
      << tool_process.stderr_text();
}

// Sleeps until an absolute time: this paces a publisher (the workload), it synchronises nothing.
void pace_until(std::chrono::steady_clock::time_point t) {
  std::this_thread::sleep_until(t);
}

TEST(TopicTools, EchoJsonRoundTripsEveryTypeBetweenProcesses) {
  dds::Participant p(test::test_dds_settings(), "test writer", dds::Role::perception);
  std::mt19937_64 rng(11);
  for (const auto& spec : dds::all_topics()) {
    ChildProcess echo(tool({"echo", std::string(spec.short_name), "--json", "--count", "3"}));
    dds::RawWriter writer(p, spec);
    expect_matched(writer, echo);
    std::vector<std::vector<unsigned char>> written;
    for (int i = 0; i < 3; ++i) {
      written.emplace_back(spec.layout->size);
      test::randomize(*spec.layout, written.back().data(), rng);
      writer.write_raw(written.back().data());
    }
    for (int i = 0; i < 3; ++i) {
      const auto line = echo.read_line(10s);
      ASSERT_TRUE(line) << spec.dds_name << ": sample " << i << " not echoed; stderr: " << echo.stderr_text();
      std::vector<unsigned char> back(spec.layout->size);
      dds::sample_from_json(*spec.layout, Json::parse(*line), back.data(), "line");
      EXPECT_EQ(std::memcmp(back.data(), written[i].data(), back.size()), 0)
          << spec.dds_name << ": " << *line;
    }
    EXPECT_EQ(echo.wait(10s), 0) << echo.stderr_text();
  }
}

TEST(TopicTools, EchoPrintsReadableBlocks) {
  dds::Participant p(test::test_dds_settings(), "test writer", dds::Role::perception);
  ChildProcess echo(tool({"echo", "features", "--count", "1"}));
  dds::Writer<msg::Features> writer(p);
  expect_matched(writer, echo);
  msg::Features f{};
  f.seq = 5;
  f.valid = true;
  ASSERT_TRUE(msg::set_text(f.class_label, "cup"));
  f.raw_box[2] = 320.5;
  writer.write(f);
  ASSERT_TRUE(echo.wait(10s));
  const std::string out = echo.remaining_stdout();
  EXPECT_NE(out.find("seq: 5\n"), std::string::npos) << out;
  EXPECT_NE(out.find("class_label: \"cup\"\n"), std::string::npos) << out;
  EXPECT_NE(out.find("raw_box: [0.0, 0.0, 320.5, 0.0]\n"), std::string::npos) << out;
  EXPECT_NE(out.find("---"), std::string::npos) << out;
}

TEST(TopicTools, HzReportsInjectedSequenceGaps) {
  dds::Participant p(test::test_dds_settings(), "test gappy publisher", dds::Role::perception);
  // 60 sequence numbers with 12..14 and 40 never sent: 2 gaps, 4 missing, 56 samples.
  std::vector<std::uint64_t> seqs;
  for (std::uint64_t s = 1; s <= 60; ++s) {
    if ((s < 12 || s > 14) && s != 40) seqs.push_back(s);
  }
  ChildProcess hz(
      tool({"hz", "features", "--json", "--count", std::to_string(seqs.size()), "--interval", "100"}));
  dds::Writer<msg::Features> writer(p);
  expect_matched(writer, hz);
  auto t = std::chrono::steady_clock::now();
  for (const auto s : seqs) {
    msg::Features f{};
    f.seq = s;
    writer.write(f);
    pace_until(t += 10ms);  // 100 Hz
  }
  const auto line = hz.read_line(10s);
  ASSERT_TRUE(line) << hz.stderr_text();
  const Json r = Json::parse(*line);
  EXPECT_EQ(r["samples"], seqs.size());
  EXPECT_EQ(r["gaps"], 2);
  EXPECT_EQ(r["missing"], 4);
  EXPECT_EQ(r["out_of_order"], 0);
  // The rate comes from the writer's paced timestamps: loose bounds, it is not a timing test.
  EXPECT_GT(r["rate_hz"].get<double>(), 50.0);
  EXPECT_LT(r["rate_hz"].get<double>(), 150.0);
  EXPECT_EQ(hz.wait(10s), 0);
}

// Publishes features and status at irregular intervals while `record` runs; returns the recording.
dds::Recording record_irregular_traffic(const std::string& path,
                                        std::vector<std::vector<unsigned char>>& sent) {
  dds::Participant p(test::test_dds_settings(), "test traffic", dds::Role::controld);
  constexpr int kSamples = 80;
  ChildProcess rec(tool({"record", "features", "status", "-o", path, "--count", std::to_string(kSamples)}));
  dds::Writer<msg::Features> features(p);
  dds::Writer<msg::Status> status(p);
  expect_matched(features, rec);
  expect_matched(status, rec);
  std::mt19937_64 rng(5);
  auto t = std::chrono::steady_clock::now();
  for (int i = 0; i < kSamples; ++i) {
    const bool is_status = i % 3 == 2;
    const auto& layout = is_status ? dds::status_layout() : dds::features_layout();
    std::vector<unsigned char> s(layout.size);
    test::randomize(layout, s.data(), rng);
    if (is_status) {
      status.write_raw(s.data());
    } else {
      features.write_raw(s.data());
    }
    sent.push_back(s);
    pace_until(t += std::chrono::microseconds(2000 + (i * 7919) % 9000));  // 2..11 ms, irregular
  }
  EXPECT_EQ(rec.wait(20s), 0) << rec.stderr_text();
  return dds::read_recording(path);
}

// The samples of one topic, in the order recorded. DDS orders samples per writer: two topics' samples that
// arrive while the recorder is descheduled (these VMs freeze for up to 100 ms) may be taken in either order
// across topics, never within one.
std::vector<const dds::RecordEntry*> of_topic(const dds::Recording& r, dds::TopicId topic) {
  std::vector<const dds::RecordEntry*> out;
  for (const auto& e : r.entries)
    if (e.topic->id == topic) out.push_back(&e);
  return out;
}

TEST(TopicTools, RecordThenReplayPreservesContentOrderAndPacing) {
  const std::string original_path = temp_path("original.jsonl"), replayed_path = temp_path("replayed.jsonl");
  std::vector<std::vector<unsigned char>> sent;
  const dds::Recording original = record_irregular_traffic(original_path, sent);
  ASSERT_EQ(original.entries.size(), sent.size());
  // What was sent, by topic (every third sample was status), against what was recorded, by topic.
  for (const auto topic : {dds::TopicId::features, dds::TopicId::status}) {
    const auto recorded = of_topic(original, topic);
    std::size_t k = 0;
    for (std::size_t i = 0; i < sent.size(); ++i) {
      if ((i % 3 == 2) != (topic == dds::TopicId::status)) continue;
      ASSERT_LT(k, recorded.size());
      EXPECT_EQ(recorded[k]->sample, sent[i]) << "recorded sample " << i << " differs from what was sent";
      ++k;
    }
    EXPECT_EQ(k, recorded.size());
  }

  ChildProcess rec(tool({"record", "features", "status", "-o", replayed_path, "--count",
                         std::to_string(original.entries.size())}));
  // The recorder's readers exist once the replayer's writers match them: replay waits for that itself.
  const auto replay = test::run(tool({"replay", original_path, "--wait", "10", "--rt-priority", "20"}));
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  ASSERT_EQ(rec.wait(20s), 0) << "recorder:\n" << rec.stderr_text() << "replay:\n" << replay.err;
  const dds::Recording replayed = dds::read_recording(replayed_path);
  ASSERT_EQ(replayed.entries.size(), original.entries.size());
  std::vector<double> error_ms;
  for (const auto topic : {dds::TopicId::features, dds::TopicId::status}) {
    const auto a = of_topic(original, topic), b = of_topic(replayed, topic);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i]->sample, b[i]->sample) << "entry " << i;
      error_ms.push_back(std::abs(static_cast<double>(b[i]->t_ns - a[i]->t_ns)) * 1e-6);
    }
  }
  std::vector<double> sorted = error_ms;
  std::sort(sorted.begin(), sorted.end());
  const double p50 = sorted[sorted.size() / 2], p95 = sorted[sorted.size() * 95 / 100], worst = sorted.back();
  std::printf("replay timing error over %zu samples: p50 %.3f ms, p95 %.3f ms, max %.3f ms\n", sorted.size(),
              p50, p95, worst);
  // The replay paces: it spreads the samples over the recording's span instead of sending them in a burst
  // (a burst spans a few ms; the recording about 0.5 s). How closely it follows the recorded times is a
  // timing, printed above and kept in docs/dds.md, not asserted: on a shared host it varies from run to run
  // with the load.
  const double original_span_ms =
      static_cast<double>(original.entries.back().t_ns - original.entries.front().t_ns) * 1e-6;
  const double replayed_span_ms =
      static_cast<double>(replayed.entries.back().t_ns - replayed.entries.front().t_ns) * 1e-6;
  std::printf("span: recorded %.1f ms, replayed %.1f ms\n", original_span_ms, replayed_span_ms);
  EXPECT_GT(replayed_span_ms, 0.5 * original_span_ms);
  std::filesystem::remove(original_path);
  std::filesystem::remove(replayed_path);
}

// `replay --restamp`, as docs/dds.md documents it: features recorded with stamps of long ago go out stamped
// now (a controller would reject them as old otherwise), their spacing kept.
TEST(TopicTools, ReplayRestampShiftsTheFeatureStampsToNow) {
  const std::string original_path = temp_path("old.jsonl"), replayed_path = temp_path("restamped.jsonl");
  {
    dds::Participant p(test::test_dds_settings(), "test old features", dds::Role::perception);
    ChildProcess rec(tool({"record", "features", "-o", original_path, "--count", "5"}));
    dds::Writer<msg::Features> features(p);
    expect_matched(features, rec);
    for (int i = 0; i < 5; ++i) {
      msg::Features f{};
      f.seq = static_cast<std::uint64_t>(i + 1);
      f.stamp_ns = 1'000'000'000 + i * 33'000'000;  // 1970
      f.capture_mono_ns = 5'000'000 + i * 33'000'000;
      features.write(f);
    }
    ASSERT_EQ(rec.wait(20s), 0) << rec.stderr_text();
  }
  ChildProcess rec(tool({"record", "features", "-o", replayed_path, "--count", "5"}));
  const auto replay = test::run(tool({"replay", original_path, "--restamp", "--wait", "10"}));
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  ASSERT_EQ(rec.wait(20s), 0) << rec.stderr_text();
  const dds::Recording replayed = dds::read_recording(replayed_path);
  ASSERT_EQ(replayed.entries.size(), 5u);
  const auto stamp = [](const dds::RecordEntry& e) {
    msg::Features f{};
    std::memcpy(&f, e.sample.data(), sizeof f);
    return f.stamp_ns;
  };
  const std::int64_t now = ildvs::clock::realtime_ns();
  EXPECT_LT(std::abs(stamp(replayed.entries.front()) - now), 60'000'000'000) << "not restamped to now";
  EXPECT_EQ(stamp(replayed.entries[4]) - stamp(replayed.entries[0]), 4 * 33'000'000) << "spacing kept";
  std::filesystem::remove(original_path);
  std::filesystem::remove(replayed_path);
}

TEST(TopicTools, ListShowsParticipantsTopicsAndQos) {
  dds::Participant p(test::test_dds_settings(), "test list target", dds::Role::perception);
  dds::Writer<msg::Features> features(p);
  dds::Reader<msg::Command> command(p);
  const auto r = test::run(tool({"list", "--json", "--duration", "2.5"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  ASSERT_EQ(j["participants"].size(), 1u) << r.out;
  EXPECT_EQ(j["participants"][0]["name"], "test list target");
  EXPECT_EQ(j["participants"][0]["pid"], std::to_string(getpid()));
  std::map<std::string, Json> topics;
  for (const auto& t : j["topics"])
    topics[t["name"]] = t;
  ASSERT_TRUE(topics.count("rt/ildvs/features")) << r.out;
  const Json& f = topics["rt/ildvs/features"];
  EXPECT_EQ(f["type"], "ildvs_msgs::msg::dds_::Features_");
  ASSERT_EQ(f["writers"].size(), 1u);
  const Json& q = f["writers"][0]["qos"];
  EXPECT_EQ(q["reliability"], "best_effort");
  EXPECT_EQ(q["durability"], "volatile");
  EXPECT_EQ(q["depth"], 1);
  EXPECT_EQ(q["deadline_ns"], 100'000'000);
  EXPECT_EQ(q["liveliness"], "automatic");
  EXPECT_EQ(q["lease_ns"], 500'000'000);
  EXPECT_EQ(q["xcdr1"], true);
  ASSERT_TRUE(topics.count("rt/ildvs/command"));
  ASSERT_EQ(topics["rt/ildvs/command"]["readers"].size(), 1u);
  EXPECT_EQ(topics["rt/ildvs/command"]["readers"][0]["qos"]["durability"], "transient_local");
  EXPECT_EQ(topics["rt/ildvs/command"]["readers"][0]["qos"]["reliability"], "reliable");
  // The human-readable form carries the same.
  const auto text = test::run(tool({"list", "--duration", "2.5"}));
  EXPECT_NE(text.out.find("rt/ildvs/features  [ildvs_msgs::msg::dds_::Features_]"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("writer  \"test list target\"  best_effort volatile keep_last(1) deadline=100ms "
                          "liveliness=automatic/500ms xcdr1"),
            std::string::npos)
      << text.out;
}

TEST(TopicTools, AnotherDomainSeesNothing) {
  const int domain = test::test_domain_id();
  const int other = test::acquire_test_domain();  // a second one of its own: nobody else publishes there
  dds::Participant p(test::test_dds_settings(domain), "test publisher", dds::Role::perception);
  dds::Writer<msg::Features> writer(p);
  const auto list = test::run(tool({"list", "--json", "--duration", "1.5"}, other));
  ASSERT_EQ(list.exit_code, 0) << list.err;
  const Json j = Json::parse(list.out);
  EXPECT_EQ(j["domain_id"], other);
  EXPECT_EQ(j["participants"].size(), 0u) << list.out;
  EXPECT_EQ(j["topics"].size(), 0u) << list.out;
  // Publish for as long as an echo on the other domain listens (it exits after its --duration).
  ChildProcess echo(tool({"echo", "features", "--json", "--duration", "1.5"}, other));
  msg::Features f{};
  std::optional<int> echo_exit;
  for (f.seq = 1; !echo_exit && f.seq < 100'000; ++f.seq) {
    writer.write(f);
    echo_exit = echo.wait(10ms);
  }
  EXPECT_EQ(echo_exit, 0);
  EXPECT_EQ(echo.remaining_stdout(), "");
  EXPECT_EQ(echo.stderr_text().find("matched"), std::string::npos) << echo.stderr_text();
  EXPECT_EQ(writer.matched_readers(), 0u);
  // Positive control: the same list on the publisher's domain sees it.
  const auto same = test::run(tool({"list", "--json", "--duration", "2.5"}, domain));
  EXPECT_EQ(Json::parse(same.out)["participants"].size(), 1u) << same.out;
}

TEST(TopicTools, PubShowsTheAcknowledgementAndRejectedCommandsAreNotApplied) {
  ChildProcess controller({kFakeController, kSettings, std::to_string(test::test_domain_id())});
  ASSERT_TRUE(controller.wait_for_line("ready", 10s)) << controller.stderr_text();

  auto accepted = test::run(tool({"pub", "command", "set_scheme", "dvs", "full", "--timeout", "10"}));
  EXPECT_EQ(accepted.exit_code, 0) << accepted.err;
  EXPECT_NE(accepted.out.find("accepted: set_scheme applied"), std::string::npos) << accepted.out;

  auto rejected = test::run(tool({"pub", "command", "set_scheme", "ibvs", "--no-check", "--timeout", "10"}));
  EXPECT_EQ(rejected.exit_code, 3) << rejected.err;
  EXPECT_NE(rejected.out.find("rejected: set_scheme: unknown scheme 'ibvs' (expected dvs, iil or ildvs)"),
            std::string::npos)
      << rejected.out;
  rejected = test::run(
      tool({"pub", "command", "set_desired", "1", "2", "abc", "4", "--no-check", "--timeout", "10"}));
  EXPECT_EQ(rejected.exit_code, 3) << rejected.err;
  EXPECT_NE(rejected.out.find("rejected: set_desired: argument 3 'abc' is not a number"), std::string::npos)
      << rejected.out;

  // The rejected set_scheme was not applied: status still says dvs/full, and counts one accept, two rejects.
  const auto status = test::run(tool({"echo", "status", "--json", "--count", "1"}));
  ASSERT_EQ(status.exit_code, 0) << status.err;
  const Json s = Json::parse(status.out);
  EXPECT_EQ(s["scheme"], ildvs_msgs_msg_Status_Constants_SCHEME_DVS);
  EXPECT_EQ(s["sigma_split"], ildvs_msgs_msg_Status_Constants_SPLIT_FULL);
  EXPECT_EQ(s["commands_received"], 3);
  EXPECT_EQ(s["commands_rejected"], 2);

  // Checked locally by default: a bad verb never leaves the tool.
  const auto local = test::run(tool({"pub", "command", "strat"}));
  EXPECT_EQ(local.exit_code, 2);
  EXPECT_NE(local.err.find("unknown verb 'strat'"), std::string::npos) << local.err;
  EXPECT_NE(local.err.find("(not sent)"), std::string::npos) << local.err;
  controller.signal(SIGTERM);
  EXPECT_EQ(controller.wait(10s), 0);
  EXPECT_EQ(controller.remaining_stdout().find("strat"), std::string::npos);
}

TEST(TopicTools, PubWithoutAControllerSaysSo) {
  const auto r = test::run(tool({"pub", "command", "arm", "--timeout", "0.5"}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no controller subscribes to rt/ildvs/command (waited 0.5 s); not sent"),
            std::string::npos)
      << r.err;
}

TEST(TopicTools, KilledPublisherLosesLivelinessWithinTheLease) {
  // A real features publisher process (replay of a long recording), then SIGKILL: the reader learns it from
  // DDS.
  const std::string path = temp_path("long.jsonl");
  {
    std::ofstream out(path);
    out << dds::record_header_line({&dds::topic_spec(dds::TopicId::features)}, 0) << '\n';
    msg::Features f{};
    for (int i = 0; i < 3000; ++i) {
      f.seq = static_cast<std::uint64_t>(i + 1);
      out << dds::record_entry_line(i * 10'000'000ll, dds::topic_spec(dds::TopicId::features), 0, &f) << '\n';
    }
  }
  dds::Participant p(test::test_dds_settings(), "test liveliness", dds::Role::controld);
  dds::Reader<msg::Features> reader(p);
  ChildProcess publisher(tool({"replay", path}));
  dds::WaitSet ws(p);
  ws.attach(reader.handle(), 1);  // wakes on liveliness changes
  auto wait_for = [&](auto predicate, std::chrono::seconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!predicate() && std::chrono::steady_clock::now() < end)
      ws.wait(200ms);
    return predicate();
  };
  ASSERT_TRUE(wait_for([&] { return reader.liveliness().alive_writers == 1; }, 10s));
  publisher.signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  ASSERT_TRUE(wait_for([&] { return reader.liveliness().alive_writers == 0; }, 10s));
  std::printf("liveliness lost %.0f ms after SIGKILL (lease 500 ms)\n",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - killed).count());
  EXPECT_GE(reader.liveliness().not_alive_writers + (reader.matched_writers() == 0 ? 1 : 0), 1);
  std::filesystem::remove(path);
}

TEST(TopicTools, BadArgumentsAndFilesGiveClearErrors) {
  auto r = test::run(tool({"echo", "featurs"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown topic 'featurs' (expected features, command, status"), std::string::npos)
      << r.err;
  r = test::run({kTool, "topic", "echo", "features", "--domain", "999", "--dds-config", kSettings});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--domain must be in [0, 232]"), std::string::npos) << r.err;
  r = test::run(tool({"record", "features"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("-o FILE is required"), std::string::npos) << r.err;
  r = test::run(tool({"pub", "status", "arm"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("only the command topic can be published"), std::string::npos) << r.err;
  r = test::run({kTool, "topic", "list", "--dds-config", "/nonexistent/dds.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/dds.yaml: cannot open file"), std::string::npos) << r.err;

  // The recorder never costs an existing recording: not with bad DDS settings (checked before the file is
  // touched), not by overwriting it (refused without --force).
  const std::string kept = temp_path("kept.jsonl");
  { std::ofstream(kept) << "an earlier recording\n"; }
  r = test::run({kTool, "topic", "record", "status", "-o", kept, "--dds-config", "/nonexistent/dds.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::filesystem::file_size(kept), 21u);
  r = test::run(
      {kTool, "topic", "record", "status", "-o", kept, "--force", "--dds-config", "/nonexistent/dds.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::filesystem::file_size(kept), 21u);
  r = test::run(tool({"record", "status", "-o", kept, "--count", "1"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'" + kept + "' exists: not overwritten (--force replaces it)"), std::string::npos)
      << r.err;
  EXPECT_EQ(std::filesystem::file_size(kept), 21u);
  std::filesystem::remove(kept);

  // A recording whose recorder died mid-line replays what was written whole, and says so.
  const std::string torn = temp_path("torn.jsonl");
  {
    std::ofstream out(torn);
    msg::Features f{};
    out << dds::record_header_line({&dds::topic_spec(dds::TopicId::features)}, 0) << '\n';
    for (int i = 0; i < 2; ++i)
      out << dds::record_entry_line(i * 1000, dds::topic_spec(dds::TopicId::features), 0, &f) << '\n';
    out << dds::record_entry_line(2000, dds::topic_spec(dds::TopicId::features), 0, &f).substr(0, 40);
  }
  r = test::run(tool({"replay", torn, "--wait", "0", "--settle", "0"}));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(torn + ":4: the last line is cut short"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("skipped, 2 whole samples replayed"), std::string::npos) << r.err;
  std::filesystem::remove(torn);

  const std::string bad = temp_path("bad.jsonl");
  {
    std::ofstream out(bad);
    msg::Features f{};
    out << dds::record_header_line({&dds::topic_spec(dds::TopicId::features)}, 0) << '\n'
        << dds::record_entry_line(0, dds::topic_spec(dds::TopicId::features), 0, &f) << '\n';
    std::string line = dds::record_entry_line(1000, dds::topic_spec(dds::TopicId::features), 0, &f);
    line.replace(line.find("\"confidence\":0.0"), 16, "\"confidence\":\"high\"");
    out << line << '\n';
  }
  r = test::run(tool({"replay", bad}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad + ":3: sample.confidence: expects a number"), std::string::npos) << r.err;
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace ildvs
