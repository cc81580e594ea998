// The state envelope (node/envelope.hpp): weight 1 inside the demonstrations' range, the smoothstep down to 0
// at range + margin, the dimension furthest out (in margins) named, NaN treated as infinitely far.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "node/envelope.hpp"

namespace ildvs::node {
namespace {

StateEnvelope sample_envelope() {
  StateEnvelope e;
  e.lower << 10, 20, 30, 40, 30.0, -50.0, 5.0, -20, -10, -5;
  e.upper << 60, 70, 90, 95, 60.0, -0.5, 55.0, 10, 75, 20;
  e.margin << 25, 25, 25, 25, 10, 10, 10, 17.45, 17.45, 17.45;
  return e;
}

StateVector centre(const StateEnvelope& e) {
  return 0.5 * (e.lower + e.upper);
}

TEST(NodeEnvelope, InsideTheBoundsHasWeightOne) {
  const StateEnvelope e = sample_envelope();
  for (const StateVector& x : {centre(e), e.lower, e.upper}) {
    const EnvelopeCheck c = check_envelope(e, x);
    EXPECT_TRUE(c.inside);
    EXPECT_EQ(c.weight, 1.0);
    EXPECT_EQ(c.dimension, -1);
    EXPECT_EQ(c.block, StateBlock::none);
    EXPECT_EQ(c.excess, 0.0);
  }
}

TEST(NodeEnvelope, WeightIsTheSmoothstepOfTheExcessInMargins) {
  const StateEnvelope e = sample_envelope();
  for (const double fraction : {0.1, 0.25, 0.5, 0.75, 0.9}) {
    StateVector x = centre(e);
    x[5] = e.upper[5] + fraction * e.margin[5];  // position y, above its bound
    const EnvelopeCheck c = check_envelope(e, x);
    const double t = 1.0 - fraction;
    EXPECT_FALSE(c.inside);
    EXPECT_NEAR(c.weight, t * t * (3.0 - 2.0 * t), 1e-12) << fraction;
    EXPECT_EQ(c.dimension, 5);
    EXPECT_EQ(c.block, StateBlock::position);
    EXPECT_NEAR(c.excess, fraction * e.margin[5], 1e-12);
  }
  StateVector x = centre(e);
  x[8] = e.lower[8] - e.margin[8];  // exactly at the margin, and beyond
  EXPECT_EQ(check_envelope(e, x).weight, 0.0);
  x[8] = e.lower[8] - 40.0 * e.margin[8];
  const EnvelopeCheck far = check_envelope(e, x);
  EXPECT_EQ(far.weight, 0.0);
  EXPECT_EQ(far.block, StateBlock::orientation);
  EXPECT_NEAR(far.excess, 40.0 * e.margin[8], 1e-9);
}

TEST(NodeEnvelope, WeightFallsMonotonicallyAndContinuously) {
  const StateEnvelope e = sample_envelope();
  double previous = 1.0;
  for (int k = 0; k <= 1000; ++k) {
    StateVector x = centre(e);
    x[0] = e.upper[0] + 1.2 * e.margin[0] * k / 1000.0;
    const double w = check_envelope(e, x).weight;
    EXPECT_LE(w, previous);
    EXPECT_LT(previous - w, 2e-3) << k;  // max slope of smoothstep is 1.5 per margin: 1.8e-3 per step
    previous = w;
  }
  EXPECT_EQ(previous, 0.0);
}

TEST(NodeEnvelope, TheDimensionFurthestOutInMarginsSetsTheWeight) {
  const StateEnvelope e = sample_envelope();
  StateVector x = centre(e);
  x[1] = e.upper[1] + 5.0;  // features: 5 of 25 (0.2 margins)
  x[6] = e.lower[6] - 4.0;  // position z: 4 of 10 (0.4 margins), smaller in units but further in margins
  const EnvelopeCheck c = check_envelope(e, x);
  EXPECT_EQ(c.dimension, 6);
  EXPECT_EQ(c.block, StateBlock::position);
  EXPECT_NEAR(c.excess, 4.0, 1e-12);
  EXPECT_NEAR(c.weight, 0.6 * 0.6 * (3.0 - 1.2), 1e-12);
  for (int i = 0; i < kStateSize; ++i)
    EXPECT_EQ(block_of(i), i < 4   ? StateBlock::features
                           : i < 7 ? StateBlock::position
                                   : StateBlock::orientation);
}

TEST(NodeEnvelope, NonFiniteStatesAreOutside) {
  const StateEnvelope e = sample_envelope();
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    StateVector x = centre(e);
    x[3] = bad;
    const EnvelopeCheck c = check_envelope(e, x);
    EXPECT_FALSE(c.inside);
    EXPECT_EQ(c.weight, 0.0);
    EXPECT_EQ(c.dimension, 3);
  }
}

TEST(NodeEnvelope, TheDefaultIsUnbounded) {
  const StateEnvelope e;
  EXPECT_FALSE(e.bounded());
  StateVector x = StateVector::Constant(1e12);
  EXPECT_EQ(check_envelope(e, x).weight, 1.0);
  EXPECT_TRUE(sample_envelope().bounded());
}

}  // namespace
}  // namespace ildvs::node
