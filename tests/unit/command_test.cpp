// Command validation: every verb with good and bad arguments, stale and future commands, and error texts that
// name what is wrong.
#include "command/command.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace ildvs::command {
namespace {

constexpr std::int64_t kNow = 1'700'000'000'000'000'000;

ValidationResult run(std::string_view verb, std::string_view args, std::int64_t stamp = kNow,
                     const ValidationLimits& limits = {}) {
  return validate_command({42, 7, stamp, verb, args}, kNow, limits);
}

void expect_error(const ValidationResult& r, std::string_view fragment) {
  ASSERT_FALSE(r.ok()) << "expected an error containing '" << fragment << "'";
  EXPECT_NE(r.error.find(fragment), std::string::npos) << r.error;
}

TEST(Command, VerbsWithoutArgumentsCarryTheRequestIdentity) {
  for (auto [text, verb] :
       {std::pair{"arm", Verb::arm}, {"start", Verb::start}, {"stop", Verb::stop}, {"reset", Verb::reset}}) {
    const auto r = run(text, "  ");
    ASSERT_TRUE(r.ok()) << text << ": " << r.error;
    EXPECT_EQ(r.command->verb, verb);
    EXPECT_EQ(r.command->request_id, 42u);
    EXPECT_EQ(r.command->seq, 7u);
  }
  EXPECT_TRUE(std::holds_alternative<Start>(run("start", "").command->command));
  EXPECT_TRUE(std::holds_alternative<Reset>(run("reset", "").command->command));
}

TEST(Command, VerbsWithoutArgumentsRejectExtraArguments) {
  expect_error(run("arm", " now "), "arm: takes no arguments, got 'now'");
}

TEST(Command, UnknownAndEmptyVerbsListTheValidOnes) {
  expect_error(run("strat", ""), "unknown verb 'strat' (expected one of arm, start, stop, reset, set_scheme");
  expect_error(run("", ""), "unknown verb ''");
  expect_error(run("ARM", ""), "unknown verb 'ARM'");
}

TEST(Command, SetSchemeParsesSchemeAndOptionalSplit) {
  auto r = run("set_scheme", "dvs");
  ASSERT_TRUE(r.ok()) << r.error;
  auto s = std::get<SetScheme>(r.command->command);
  EXPECT_EQ(s.scheme, Scheme::dvs);
  EXPECT_FALSE(s.split.has_value());
  r = run("set_scheme", "ildvs\tfull");
  ASSERT_TRUE(r.ok()) << r.error;
  s = std::get<SetScheme>(r.command->command);
  EXPECT_EQ(s.scheme, Scheme::ildvs);
  EXPECT_EQ(s.split, SigmaSplit::full);
  EXPECT_EQ(std::get<SetScheme>(run("set_scheme", "iil paper").command->command).split, SigmaSplit::paper);
}

TEST(Command, SetSchemeErrorsNameTheBadWord) {
  expect_error(run("set_scheme", ""), "set_scheme: needs a scheme (dvs|iil|ildvs)");
  expect_error(run("set_scheme", "ibvs"), "unknown scheme 'ibvs' (expected dvs, iil or ildvs)");
  expect_error(run("set_scheme", "dvs half"), "unknown split 'half' (expected paper or full)");
  expect_error(run("set_scheme", "dvs full extra"), "got 3 arguments");
}

TEST(Command, SetTargetTakesTheWholeTrimmedLabel) {
  const auto r = run("set_target", "  cell phone ");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(std::get<SetTarget>(r.command->command).text(), "cell phone");
  expect_error(run("set_target", " "), "set_target: needs the detector class label");
  expect_error(run("set_target", std::string(64, 'x')), "label is 64 characters, at most 63");
  expect_error(run("set_target", "cup\x01"), "control character");
}

TEST(Command, SetDesiredFromABoxGivesTheCornersInOrder) {
  const auto r = run("set_desired", "100 50 300 250.5");
  ASSERT_TRUE(r.ok()) << r.error;
  const CornerFeatures c = std::get<SetDesired>(r.command->command).corners;
  CornerFeatures expected;
  expected << 100, 50, 100, 250.5, 300, 250.5, 300, 50;
  EXPECT_EQ(c, expected);
}

TEST(Command, SetDesiredFromCornersMustBeABox) {
  const auto r = run("set_desired", "100 50 100 250 300 250 300 50");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(std::get<SetDesired>(r.command->command).corners(5), 250);
  expect_error(run("set_desired", "100 50 101 250 300 250 300 50"), "u2 must equal u1 (101 vs 100)");
  expect_error(run("set_desired", "100 50 100 250 300 250 300 51"), "v4 must equal v1 (51 vs 50)");
}

TEST(Command, SetDesiredErrorsNameTheArgument) {
  expect_error(run("set_desired", "1 2 3"), "needs 4 numbers (u_min v_min u_max v_max) or 8");
  expect_error(run("set_desired", "1 2 abc 4"), "argument 3 'abc' is not a number");
  expect_error(run("set_desired", "1 2 3e999 4"), "argument 3 '3e999' is not a number");
  expect_error(run("set_desired", "1 2 nan 4"), "argument 3 'nan' is not finite");
  expect_error(run("set_desired", "300 50 100 250"), "u_min 300 must be below u_max 100");
  expect_error(run("set_desired", "100 250 300 250"), "v_min 250 must be below v_max 250");
  ValidationLimits limits;
  limits.image_width = 640;
  limits.image_height = 480;
  expect_error(run("set_desired", "100 50 1281 250", kNow, limits), "more than an image width (640) beyond");
  expect_error(run("set_desired", "100 -481 300 250", kNow, limits),
               "more than an image height (480) beyond");
  EXPECT_TRUE(run("set_desired", "0 0 640 480", kNow, limits).ok());
  // The cup task's goal: the square of a box cut by the right and bottom borders.
  EXPECT_TRUE(run("set_desired", "403.6 240.6 641.5 478.5", kNow, limits).ok());
  EXPECT_TRUE(run("set_desired", "-640 -480 1280 960", kNow, limits).ok());
}

TEST(Command, StaleAndFutureCommandsAreNotApplied) {
  expect_error(run("start", "", kNow - 3'000'000'000),
               "start: command is 3 s old (at most 2 s): not applied");
  expect_error(run("start", "", kNow + 1'000'000'000), "stamped 1 s in the future");
  EXPECT_TRUE(run("start", "", kNow - 1'999'000'000).ok());
  EXPECT_TRUE(run("start", "", kNow + 400'000'000).ok());
}

// A stop acts whatever its stamp: a laptop whose clock is 3 s behind, or an NTP step on the robot PC, must
// not make it "not applied" while the robot moves. Its age is carried for the log.
TEST(Command, AStopIsValidWhateverItsStampAndCarriesItsAge) {
  const auto old = run("stop", "", kNow - 3'000'000'000);
  ASSERT_TRUE(old.ok()) << old.error;
  EXPECT_EQ(old.command->verb, Verb::stop);
  EXPECT_EQ(old.command->age_ns, 3'000'000'000);
  EXPECT_TRUE(old.command->stamp_out_of_range);
  const auto future = run("stop", "", kNow + 5'000'000'000);
  ASSERT_TRUE(future.ok()) << future.error;
  EXPECT_EQ(future.command->age_ns, -5'000'000'000);
  EXPECT_TRUE(future.command->stamp_out_of_range);
  const auto fresh = run("stop", "", kNow - 1'000'000);
  ASSERT_TRUE(fresh.ok());
  EXPECT_FALSE(fresh.command->stamp_out_of_range);
  // Still a well-formed stop: arguments are an error, as for every verb.
  expect_error(run("stop", "now", kNow - 3'000'000'000), "stop: takes no arguments, got 'now'");
}

// Stamps at the ends of the int64 range: their age does not fit in an int64 (UBSan reports the wrap in the
// old arithmetic); saturated, they are simply very old or very far ahead.
TEST(Command, StampsAtTheEndsOfTheRangeAreOldOrFutureNotWrapped) {
  expect_error(run("start", "", std::numeric_limits<std::int64_t>::min()), "start: command is ");
  expect_error(run("start", "", std::numeric_limits<std::int64_t>::min()), "s old");
  expect_error(run("start", "", std::numeric_limits<std::int64_t>::max()), "in the future");
  const auto oldest = run("stop", "", std::numeric_limits<std::int64_t>::min());
  ASSERT_TRUE(oldest.ok());
  EXPECT_EQ(oldest.command->age_ns, std::numeric_limits<std::int64_t>::max());
  const auto newest = run("stop", "", std::numeric_limits<std::int64_t>::max());
  ASSERT_TRUE(newest.ok());
  EXPECT_LT(newest.command->age_ns, 0);
}

TEST(Command, VerbNamesRoundTrip) {
  for (auto v : {Verb::arm, Verb::start, Verb::stop, Verb::reset, Verb::set_scheme, Verb::set_target,
                 Verb::set_desired}) {
    EXPECT_EQ(parse_verb(to_string(v)), v);
  }
  EXPECT_FALSE(parse_verb("halt").has_value());
}

}  // namespace
}  // namespace ildvs::command
