// JSON encoding of samples: exact round trips (extreme and non-finite values included) and strict decoding
// errors that name the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "dds/msgs.hpp"
#include "dds/sample_json.hpp"
#include "error_message.hpp"
#include "support/random_sample.hpp"

namespace ildvs::dds {
namespace {

using Json = nlohmann::ordered_json;

TEST(DdsJson, RandomSamplesOfEveryTypeRoundTripExactly) {
  std::mt19937_64 rng(4);
  for (const StructLayout* layout : {&features_layout(), &command_layout(), &status_layout()}) {
    std::vector<unsigned char> a(layout->size), b(layout->size);
    for (int n = 0; n < 300; ++n) {
      test::randomize(*layout, a.data(), rng);
      const std::string line = sample_to_json_line(*layout, a.data());
      sample_from_json(*layout, Json::parse(line), b.data(), "sample");
      ASSERT_EQ(std::memcmp(a.data(), b.data(), a.size()), 0) << layout->name << ": " << line;
    }
  }
}

TEST(DdsJson, NonFiniteAndExtremeValuesRoundTrip) {
  msg::Status s{};
  s.seq = std::numeric_limits<std::uint64_t>::max();
  s.stamp_ns = std::numeric_limits<std::int64_t>::min();
  s.eta_px = std::numeric_limits<double>::quiet_NaN();
  s.alpha = -std::numeric_limits<double>::infinity();
  s.error_px[0] = std::numeric_limits<double>::infinity();
  s.error_px[1] = -0.0;
  s.error_px[2] = std::numeric_limits<double>::denorm_min();
  s.error_px[3] = 0.1;
  s.period.p99_us = 123.456;
  ASSERT_TRUE(msg::set_text(s.ack_reason, std::string(255, 'r')));
  const Json j = sample_to_json(status_layout(), &s);
  EXPECT_EQ(j["seq"], 18446744073709551615ull);
  EXPECT_EQ(j["eta_px"], "nan");
  EXPECT_EQ(j["alpha"], "-inf");
  EXPECT_EQ(j["error_px"][0], "inf");
  EXPECT_EQ(j["period"]["p99_us"], 123.456);
  EXPECT_EQ(j.begin().key(), "seq");  // IDL order
  msg::Status back{};
  sample_from_json(status_layout(), Json::parse(j.dump()), &back, "status");
  EXPECT_TRUE(std::isnan(back.eta_px));
  back.eta_px = s.eta_px = 0;  // NaN != NaN: compare the rest bytewise
  EXPECT_EQ(std::memcmp(&s, &back, sizeof s), 0);
  EXPECT_TRUE(std::signbit(back.error_px[1]));
}

std::string decode_error(const StructLayout& layout, const std::function<void(Json&)>& corrupt) {
  std::vector<unsigned char> sample(layout.size, 0);
  Json j = sample_to_json(layout, sample.data());
  corrupt(j);
  return test::error_message<SampleError>([&] {
    sample_from_json(layout, j, sample.data(), std::string(layout.name == "Status_" ? "status" : "sample"));
  });
}

TEST(DdsJson, DecodingErrorsNameTheField) {
  const auto& st = status_layout();
  EXPECT_EQ(decode_error(st, [](Json& j) { j["period"]["p99_us"] = "fast"; }),
            "status.period.p99_us: expects a number (or \"nan\", \"inf\", \"-inf\"), got 'fast'");
  EXPECT_EQ(decode_error(st, [](Json& j) { j.erase("eta_px"); }), "status.eta_px: missing");
  EXPECT_EQ(decode_error(st, [](Json& j) { j["etta_px"] = 1; }), "status.etta_px: unknown field of Status_");
  EXPECT_EQ(decode_error(st, [](Json& j) { j["state"] = 256; }), "status.state: 256 is above 255");
  EXPECT_EQ(decode_error(st, [](Json& j) { j["seq"] = -1; }),
            "status.seq: -1 is negative for an unsigned field");
  EXPECT_EQ(decode_error(st, [](Json& j) { j["seq"] = 1.5; }), "status.seq: expects an integer, got number");
  EXPECT_EQ(decode_error(st, [](Json& j) { j["perception_alive"] = 1; }),
            "status.perception_alive: expects true or false, got number");
  EXPECT_EQ(decode_error(st, [](Json& j) { j["error_px"].erase(0); }),
            "status.error_px: expects an array of 8, got 7 elements");
  EXPECT_EQ(decode_error(st, [](Json& j) { j["twist_cmd"][2] = nullptr; }),
            "status.twist_cmd[2]: expects a number (or \"nan\", \"inf\", \"-inf\"), got null");
  EXPECT_EQ(decode_error(st, [](Json& j) { j["ack_verb"] = std::string(32, 'v'); }),
            "status.ack_verb: string of 32 bytes exceeds its bound of 31");
  EXPECT_EQ(decode_error(features_layout(), [](Json& j) { j["class_id"] = 3'000'000'000ll; }),
            "sample.class_id: 3000000000 is out of range [-2147483648, 2147483647]");
  EXPECT_EQ(decode_error(features_layout(), [](Json& j) { j = Json::array(); }),
            "sample: expects an object, got array");
}

}  // namespace
}  // namespace ildvs::dds
