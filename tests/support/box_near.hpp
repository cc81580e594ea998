// A box's four edges against expected ones within a tolerance, as one assertion that names every edge that is
// off: EXPECT_TRUE(box_near(d.box, {u_min, v_min, u_max, v_max}, 1e-4)).
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include "core/box_features.hpp"

namespace ildvs::test {

inline ::testing::AssertionResult box_near(const Box& actual, const Box& expected, double tolerance) {
  const struct {
    const char* name;
    double a, e;
  } edges[] = {{"u_min", actual.u_min, expected.u_min},
               {"v_min", actual.v_min, expected.v_min},
               {"u_max", actual.u_max, expected.u_max},
               {"v_max", actual.v_max, expected.v_max}};
  ::testing::AssertionResult result = ::testing::AssertionSuccess();
  bool ok = true;
  for (const auto& edge : edges) {
    if (!(std::abs(edge.a - edge.e) <= tolerance)) {  // NaN fails too
      if (ok) result = ::testing::AssertionFailure();
      ok = false;
      result << edge.name << " is " << edge.a << ", expected " << edge.e << " within " << tolerance << "; ";
    }
  }
  return result;
}

}  // namespace ildvs::test
