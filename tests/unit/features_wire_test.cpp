// The one conversion of a features sample to and from the wire, and its JSON: every field both ways, the
// extremes of every type, exact doubles and escaped control characters.
#include "wire/features_wire.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "dds/layout.hpp"
#include "dds/sample_json.hpp"
#include "support/random_sample.hpp"

namespace ildvs::wire {
namespace {

using Json = nlohmann::ordered_json;
using Limits64 = std::numeric_limits<std::int64_t>;
using LimitsU64 = std::numeric_limits<std::uint64_t>;

// Every field set, to values that differ from each other, so a field copied into another shows.
FeatureSample distinct_sample() {
  FeatureSample s;
  s.seq = 11;
  s.stamp_ns = 1'700'000'000'123'456'789;
  s.capture_mono_ns = 987'654'321'012;
  s.camera_id = 3;
  s.image_width = 640;
  s.image_height = 480;
  s.valid = true;
  EXPECT_TRUE(s.class_label.assign("cup"));
  s.class_id = 41;
  s.confidence = 0.8125;
  s.raw_box = {1.5, 2.25, 300.125, 400.0625};
  for (int i = 0; i < 8; ++i) {
    s.squared_corners[i] = 10.0 + i + 0.1;
    s.filtered_corners[i] = 20.0 + i + 0.3;
  }
  s.frames_in_filter = 17;
  s.filtered_capture_mono_ns = 987'654'000'000;
  s.tracked = true;
  return s;
}

// Compared in wire form, bit for bit (so -0.0 and NaN count): features_to_wire is checked field by field
// below, and RandomWireSamplesComeBackByteForByte shows it drops no field.
void expect_same(const FeatureSample& a, const FeatureSample& b) {
  const msg::Features wa = features_to_wire(a), wb = features_to_wire(b);
  EXPECT_EQ(std::memcmp(&wa, &wb, sizeof wa), 0)
      << dds::sample_to_json_line(dds::features_layout(), &wa) << "\n"
      << dds::sample_to_json_line(dds::features_layout(), &wb);
  EXPECT_EQ(a.class_label.view(), b.class_label.view());
}

TEST(FeaturesWire, EveryFieldGoesToItsWireField) {
  const FeatureSample s = distinct_sample();
  const msg::Features m = features_to_wire(s);
  EXPECT_EQ(m.seq, 11u);
  EXPECT_EQ(m.stamp_ns, 1'700'000'000'123'456'789);
  EXPECT_EQ(m.capture_mono_ns, 987'654'321'012);
  EXPECT_EQ(m.camera_id, 3u);
  EXPECT_EQ(m.image_width, 640u);
  EXPECT_EQ(m.image_height, 480u);
  EXPECT_TRUE(m.valid);
  EXPECT_EQ(msg::text(m.class_label), "cup");
  EXPECT_EQ(m.class_id, 41);
  EXPECT_EQ(m.confidence, 0.8125);
  EXPECT_EQ(m.raw_box[0], 1.5);
  EXPECT_EQ(m.raw_box[1], 2.25);
  EXPECT_EQ(m.raw_box[2], 300.125);
  EXPECT_EQ(m.raw_box[3], 400.0625);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(m.squared_corners[i], 10.0 + i + 0.1) << i;
    EXPECT_EQ(m.filtered_corners[i], 20.0 + i + 0.3) << i;
  }
  EXPECT_EQ(m.frames_in_filter, 17u);
  EXPECT_EQ(m.filtered_capture_mono_ns, 987'654'000'000);
  EXPECT_TRUE(m.tracked);
}

TEST(FeaturesWire, TheWireGivesTheSameSampleBackAndTheReceiveTime) {
  const FeatureSample s = distinct_sample();
  const FeatureSample back = features_from_wire(features_to_wire(s), 42);
  expect_same(s, back);
  EXPECT_EQ(back.received_mono_ns, 42);
  EXPECT_EQ(features_from_wire(features_to_wire(s)).received_mono_ns, 0);
  EXPECT_EQ(back.filtered_or_capture_mono_ns(), s.filtered_capture_mono_ns);
  FeatureSample none = s;
  none.filtered_capture_mono_ns = 0;
  EXPECT_EQ(none.filtered_or_capture_mono_ns(), s.capture_mono_ns);
}

// Random bits in every wire field (padding zero): through the sample and back gives the same bytes, so no
// wire field is left out of the mapping or copied into another.
TEST(FeaturesWire, RandomWireSamplesComeBackByteForByte) {
  std::mt19937_64 rng(16);
  for (int n = 0; n < 500; ++n) {
    msg::Features m{};
    test::randomize(dds::features_layout(), &m, rng);
    const msg::Features back = features_to_wire(features_from_wire(m));
    ASSERT_EQ(std::memcmp(&m, &back, sizeof m), 0) << dds::sample_to_json_line(dds::features_layout(), &m);
  }
}

TEST(FeaturesWire, ExtremeValuesSurviveBothWays) {
  FeatureSample s;
  s.seq = LimitsU64::max();
  s.stamp_ns = Limits64::min();
  s.capture_mono_ns = Limits64::max();
  s.camera_id = std::numeric_limits<std::uint32_t>::max();
  s.image_width = std::numeric_limits<std::uint32_t>::max();
  s.image_height = 0;
  s.valid = false;
  ASSERT_TRUE(s.class_label.assign(std::string(ClassLabel::max_size, 'z')));
  s.class_id = std::numeric_limits<std::int32_t>::min();
  s.confidence = std::numeric_limits<double>::denorm_min();
  s.raw_box = {-0.0, std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
               std::numeric_limits<double>::min()};
  s.squared_corners.setConstant(std::numeric_limits<double>::infinity());
  s.squared_corners[1] = -std::numeric_limits<double>::infinity();
  s.filtered_corners.setConstant(std::numeric_limits<double>::quiet_NaN());
  s.filtered_corners[0] = 0.1;
  s.frames_in_filter = std::numeric_limits<std::uint32_t>::max();
  s.filtered_capture_mono_ns = Limits64::min();
  s.tracked = true;
  expect_same(s, features_from_wire(features_to_wire(s)));
  expect_same(s, features_from_json(Json::parse(features_to_json(s).dump())));
  EXPECT_EQ(msg::text(features_to_wire(s).class_label).size(), ClassLabel::max_size);
}

TEST(FeaturesWire, ALabelFillingTheWholeWireBufferArrivesEmptyNotCut) {
  msg::Features m = features_to_wire(distinct_sample());
  std::memset(m.class_label, 'q', sizeof m.class_label);  // no terminating NUL: a faulty writer
  EXPECT_TRUE(features_from_wire(m).class_label.empty());
}

TEST(ClassLabel, TakesTheWiresBoundAndNothingLongerOrWithANul) {
  ClassLabel label;
  EXPECT_TRUE(label.assign(std::string(63, 'a')));
  EXPECT_EQ(label.view().size(), 63u);
  EXPECT_FALSE(label.assign(std::string(64, 'a')));
  EXPECT_TRUE(label.empty()) << "a refused label leaves none, never a cut one";
  EXPECT_FALSE(label.assign(std::string("c\0p", 3)));
  EXPECT_TRUE(label.assign("mouse"));
  EXPECT_TRUE(label.assign("cup"));
  EXPECT_EQ(label.view(), "cup");
}

TEST(FeaturesJson, OneKeyPerWireFieldInWireOrderWithExactDoubles) {
  FeatureSample s = distinct_sample();
  s.confidence = 0.1 + 0.2;  // 0.30000000000000004: lost by any fixed number of decimals
  s.raw_box.u_min = 1.0 / 3.0;
  s.filtered_corners[5] = 123.456789012345678;
  const Json j = features_to_json(s);
  std::size_t i = 0;
  for (const auto& [key, value] : j.items()) {
    ASSERT_LT(i, dds::features_layout().fields.size());
    EXPECT_EQ(key, dds::features_layout().fields[i++].name);
  }
  EXPECT_EQ(i, dds::features_layout().fields.size());
  EXPECT_EQ(j["confidence"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(j["raw_box"][0].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j["class_label"], "cup");
  EXPECT_EQ(j["capture_mono_ns"], 987'654'321'012);
  // Through text and back: the same bits.
  expect_same(s, features_from_json(Json::parse(j.dump())));
}

TEST(FeaturesJson, ControlCharactersAreEscaped) {
  FeatureSample s = distinct_sample();
  ASSERT_TRUE(s.class_label.assign("a\"b\\c\nd\te\x01"));
  const std::string line = features_to_json(s).dump();
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  EXPECT_EQ(line.find('\x01'), std::string::npos) << line;
  EXPECT_NE(line.find(R"("class_label":"a\"b\\c\nd\te\u0001")"), std::string::npos) << line;
  EXPECT_EQ(features_from_json(Json::parse(line)).class_label.view(), "a\"b\\c\nd\te\x01");
}

TEST(FeaturesJson, DecodingIsStrictAndNamesTheField) {
  Json j = features_to_json(distinct_sample());
  j["raw_box"][2] = "wide";
  try {
    features_from_json(j);
    FAIL() << "a string box coordinate was accepted";
  } catch (const dds::SampleError& e) {
    EXPECT_EQ(std::string(e.what()),
              "features.raw_box[2]: expects a number (or \"nan\", \"inf\", \"-inf\"), got 'wide'");
  }
  Json long_label = features_to_json(distinct_sample());
  long_label["class_label"] = std::string(64, 'x');
  EXPECT_THROW(features_from_json(long_label), dds::SampleError);
}

}  // namespace
}  // namespace ildvs::wire
