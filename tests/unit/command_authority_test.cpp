// Who may command and how often (shared/command/authority.hpp, rate_limit.hpp): one operator at a time with a
// stop from anyone, and a token bucket whose burst and refill are exact.
#include <gtest/gtest.h>

#include <string>

#include "command/authority.hpp"
#include "command/rate_limit.hpp"

namespace ildvs::command {
namespace {

TEST(CommandAuthority, TheFirstAcceptedOperatorHoldsItUntilAStopFromAnyone) {
  CommandAuthority a;
  EXPECT_EQ(a.check(Verb::arm, "alice"), AuthorityVerdict::allowed);
  a.applied(Verb::arm, "alice", /*accepted=*/false);
  EXPECT_FALSE(a.held()) << "a refused command takes no authority";
  a.applied(Verb::arm, "alice", true);
  EXPECT_EQ(a.holder(), "alice");
  EXPECT_EQ(a.check(Verb::start, "alice"), AuthorityVerdict::allowed);
  EXPECT_EQ(a.check(Verb::start, "bob"), AuthorityVerdict::other_holder);
  EXPECT_EQ(a.check(Verb::reset, "alicex"), AuthorityVerdict::other_holder) << "whole names, not prefixes";
  EXPECT_EQ(a.check(Verb::stop, "bob"), AuthorityVerdict::allowed);
  a.applied(Verb::stop, "bob", /*accepted=*/false);
  EXPECT_FALSE(a.held()) << "a stop releases even when the controller had nothing to stop";
  a.applied(Verb::set_scheme, "bob", true);
  EXPECT_EQ(a.holder(), "bob");
}

TEST(CommandAuthority, AnUnnamedSenderMayOnlyStop) {
  CommandAuthority a;
  EXPECT_EQ(a.check(Verb::arm, ""), AuthorityVerdict::no_sender);
  EXPECT_EQ(a.check(Verb::stop, ""), AuthorityVerdict::allowed);
  a.applied(Verb::arm, "", true);
  EXPECT_FALSE(a.held());
}

TEST(CommandAuthority, ASenderLongerThanTheWireBoundStillMatchesItself) {
  CommandAuthority a;
  const std::string long_name(100, 'x');
  a.applied(Verb::arm, long_name, true);
  EXPECT_EQ(a.holder().size(), CommandAuthority::max_sender_length);
  EXPECT_EQ(a.check(Verb::start, long_name), AuthorityVerdict::allowed);
  EXPECT_EQ(a.check(Verb::start, std::string(100, 'y')), AuthorityVerdict::other_holder);
}

TEST(CommandRateLimiter, ABurstAtOnceThenTheSustainedRate) {
  CommandRateLimiter r(RateLimit{10.0, 3.0});
  const std::int64_t t0 = 5'000'000'000;
  EXPECT_TRUE(r.admit(t0));
  EXPECT_TRUE(r.admit(t0));
  EXPECT_TRUE(r.admit(t0));
  EXPECT_FALSE(r.admit(t0)) << "burst 3";
  EXPECT_FALSE(r.admit(t0 + 99'000'000)) << "0.099 s at 10/s is not yet one token";
  EXPECT_TRUE(r.admit(t0 + 100'000'000));
  EXPECT_FALSE(r.admit(t0 + 100'000'000));
  // A long quiet spell refills to the burst, not beyond.
  int admitted = 0;
  for (int i = 0; i < 10; ++i)
    admitted += r.admit(t0 + 60'000'000'000);
  EXPECT_EQ(admitted, 3);
}

TEST(CommandRateLimiter, AClockGoingBackwardsRefillsNothing) {
  CommandRateLimiter r(RateLimit{10.0, 1.0});
  EXPECT_TRUE(r.admit(2'000'000'000));
  EXPECT_FALSE(r.admit(1'000'000'000));
  EXPECT_FALSE(r.admit(2'050'000'000)) << "measured from the latest time seen, not the earlier one";
  EXPECT_TRUE(r.admit(2'100'000'000));
}

}  // namespace
}  // namespace ildvs::command
