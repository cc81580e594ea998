// The RAII layer over Cyclone DDS within one process: match, write, wait, take, QoS as configured, liveliness
// and deadline statuses, error texts. Between processes: tests/integration.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "dds/entity.hpp"
#include "support/dds_test_domain.hpp"

namespace ildvs::dds {
namespace {

using namespace std::chrono_literals;

TEST(DdsLayer, WriterAndReaderExchangeAFeaturesSampleExactly) {
  Participant p(test::test_dds_settings(), "test-layer", Role::perception);
  Writer<msg::Features> writer(p);
  Reader<msg::Features> reader(p, with_history_depth(features_qos(p.qos_timings()), 4));
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));

  msg::Features f{};
  f.seq = 12;
  f.stamp_ns = clock::realtime_ns();
  f.valid = true;
  ASSERT_TRUE(msg::set_text(f.class_label, "cup"));
  f.class_id = 41;
  f.confidence = 0.875;
  for (int i = 0; i < 8; ++i)
    f.filtered_corners[i] = 100.25 + i;
  writer.write(f);

  WaitSet ws(p);
  ws.attach(reader.data_condition(), 7);
  dds_attach_t token = 0;
  ASSERT_EQ(ws.wait(5s, {&token, 1}), 1u);
  EXPECT_EQ(token, 7);
  msg::Features got{};
  SampleInfo info;
  ASSERT_TRUE(reader.take(got, &info));
  EXPECT_EQ(std::memcmp(&got, &f, sizeof f), 0);
  EXPECT_GT(info.source_stamp_ns, 0);
  EXPECT_GT(info.received_mono_ns, 0);
  EXPECT_FALSE(reader.take(got));
  EXPECT_EQ(reader.liveliness().alive_writers, 1);
}

TEST(DdsLayer, WaitSetTimesOutAndWakes) {
  Participant p(test::test_dds_settings(), "test-waitset", Role::observer);
  Reader<msg::Status> reader(p);
  WaitSet ws(p);
  ws.attach(reader.data_condition(), 1);
  EXPECT_EQ(ws.wait(10ms), 0u);
  std::thread waker([&] { ws.wake(); });
  EXPECT_EQ(ws.wait(60s), 0u);  // returns on wake(), long before the timeout
  waker.join();
  EXPECT_THROW(ws.attach(reader.data_condition(), 0), std::invalid_argument);
}

// A reader attached to a WaitSet for its statuses keeps waking it while a status flag is set (a writer
// matched): the controller's DDS thread spun at 100 % of a core until it cleared them after each wake-up.
TEST(DdsLayer, AReadersStatusWakesAWaitSetUntilItIsCleared) {
  Participant p(test::test_dds_settings(), "test-status-wake", Role::perception);
  Reader<msg::Features> reader(p);
  WaitSet ws(p);
  ws.attach(reader.handle(), 1);
  Writer<msg::Features> writer(p);
  ASSERT_EQ(ws.wait(10s), 1u) << "the match sets the subscription-matched flag";
  EXPECT_EQ(ws.wait(10s), 1u) << "and it stays set: without clearing, every wait returns at once";
  int quiet_after = -1;
  for (int round = 0; round < 10 && quiet_after < 0; ++round) {
    reader.clear_status_changes();  // a later liveliness change may set a flag once more
    if (ws.wait(200ms) == 0) quiet_after = round;
  }
  EXPECT_GE(quiet_after, 0) << "the waitset never went quiet after clearing the flags";
  EXPECT_EQ(reader.matched_writers(), 1u) << "clearing the flags keeps the counts";
}

TEST(DdsLayer, EndpointsCarryTheTopicProfiles) {
  Participant p(test::test_dds_settings(), "test-qos", Role::operator_);
  Writer<msg::Command> writer(p);
  QosPtr q(dds_create_qos());
  ASSERT_EQ(dds_get_qos(writer.handle(), q.get()), DDS_RETCODE_OK);
  EXPECT_EQ(profile_from(q.get()), command_qos());
  Reader<msg::Features> reader(p);
  ASSERT_EQ(dds_get_qos(reader.handle(), q.get()), DDS_RETCODE_OK);
  const QosProfile f = profile_from(q.get());
  EXPECT_EQ(f, features_qos(p.qos_timings()));
  EXPECT_EQ(f.deadline_ns, 100'000'000);
  EXPECT_EQ(f.lease_ns, 500'000'000);
  EXPECT_EQ(f.reliability, Reliability::best_effort);
}

TEST(DdsLayer, DeadlineMissesAreCounted) {
  Participant p(test::test_dds_settings(), "test-deadline", Role::perception);
  QosTimings fast = p.qos_timings();
  fast.features_deadline_ns = 20'000'000;
  Writer<msg::Features> writer(p, features_qos(fast));
  Reader<msg::Features> reader(p, features_qos(fast));
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  msg::Features f{};
  f.seq = 1;
  writer.write(f);
  // Waits on the reader's status condition (deadline missed is enabled), not on a clock.
  WaitSet ws(p);
  ws.attach(reader.handle(), 1);
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (reader.deadline_misses() == 0 && std::chrono::steady_clock::now() < until)
    ws.wait(1s);
  EXPECT_GE(reader.deadline_misses(), 1u);
}

TEST(DdsLayer, ErrorsCarryTheCallAndCycloneText) {
  try {
    check(DDS_RETCODE_BAD_PARAMETER, "dds_create_reader", "rt/ildvs/features");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "dds_create_reader(rt/ildvs/features): Bad Parameter (return code -3)");
    EXPECT_EQ(e.code(), DDS_RETCODE_BAD_PARAMETER);
  }
  Settings bad = test::test_dds_settings();
  bad.cyclone_config = "/nonexistent/cyclonedds.xml";
  bad.domain_id = (bad.domain_id % 230) + 1;  // a domain not yet created by this process
  try {
    Participant p(bad, "test-bad", Role::observer);
    FAIL() << "participant created with a missing config file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("dds_create_domain(domain "), std::string::npos) << e.what();
  }
}

TEST(DdsTopics, NamesFollowRos2Conventions) {
  for (const auto& t : all_topics()) {
    EXPECT_EQ(t.dds_name, "rt/ildvs/" + std::string(t.short_name));
    EXPECT_EQ(std::string(t.descriptor->m_typename), t.type_name);
    EXPECT_EQ(t.type_name.substr(0, 23), "ildvs_msgs::msg::dds_::");
    EXPECT_EQ(t.type_name.back(), '_');
    EXPECT_EQ(find_topic(t.short_name), &t);
    EXPECT_EQ(find_topic(t.dds_name), &t);
    EXPECT_EQ(find_topic("/ildvs/" + std::string(t.short_name)), &t);
    EXPECT_EQ(t.layout->size, t.descriptor->m_size);
  }
  EXPECT_EQ(find_topic("feature"), nullptr);
  EXPECT_EQ(topic_names(), "features, command, status");
}

TEST(DdsQos, DescribeNamesEveryPolicy) {
  EXPECT_EQ(describe(features_qos()),
            "best_effort volatile keep_last(1) deadline=100ms liveliness=automatic/500ms xcdr1");
  EXPECT_EQ(describe(command_qos()),
            "reliable transient_local keep_last(8) deadline=inf liveliness=automatic/inf xcdr1");
  EXPECT_EQ(format_duration_ns(1'500'000), "1.500ms");
  EXPECT_EQ(format_duration_ns(2'000'000'000), "2s");
}

TEST(DdsMsgs, BoundedStringsRejectWhatDoesNotFit) {
  msg::Command c{};
  EXPECT_TRUE(msg::set_text(c.verb, "set_scheme"));
  EXPECT_EQ(msg::text(c.verb), "set_scheme");
  EXPECT_FALSE(msg::set_text(c.verb, std::string(32, 'x')));
  EXPECT_EQ(msg::text(c.verb), "");
  EXPECT_TRUE(msg::set_text(c.verb, std::string(31, 'x')));
  msg::set_text_truncated(c.verb, std::string(40, 'y'));
  EXPECT_EQ(msg::text(c.verb), std::string(31, 'y'));
}

}  // namespace
}  // namespace ildvs::dds
