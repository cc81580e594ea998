// The NODE's run-time path allocates nothing after construction: reset() and step() in a control loop.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "node/node_integrator.hpp"
#include "node_test_model.hpp"

namespace ildvs::node {
namespace {

void run_without_allocating(OdeMethod method, int hidden) {
  NodeModel model = testing::make_test_model(1, hidden);
  model.method = method;
  NodeIntegrator node(model);  // allocates here, once
  const NodeFeatures f0 = testing::test_start_features();
  const Pose p0 = testing::test_start_pose();
  double sink = 0.0;
  const std::uint64_t before = ildvs::testing::allocation_count();
  for (int episode = 0; episode < 3; ++episode) {
    sink += static_cast<double>(node.reset(f0, p0));
    for (int k = 0; k < 500; ++k) {
      const NodeStep s = node.step(k % 50 == 0 ? 0.1 : 1e-3);  // also a period that needs several steps
      sink += s.sigma_base.sum() + s.belief_base_T_ee.position.sum() + s.belief_features.sum();
    }
  }
  const std::uint64_t after = ildvs::testing::allocation_count();
  EXPECT_EQ(after - before, 0u) << to_string(method) << ", hidden " << hidden;
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(NodeAllocation, StepAllocatesNothingEuler) {
  run_without_allocating(OdeMethod::euler, 256);
}
TEST(NodeAllocation, StepAllocatesNothingRk4) {
  run_without_allocating(OdeMethod::rk4, 256);
}

TEST(NodeAllocation, CounterSeesAllocations) {
  // The counter is live: a vector and an Eigen dynamic matrix are both seen (Eigen's only when malloc is
  // counted).
  const std::uint64_t a = ildvs::testing::allocation_count();
  auto* v = new std::vector<int>(100);
  const std::uint64_t b = ildvs::testing::allocation_count();
  EXPECT_GE(b - a, 2u);
  delete v;
  if (ildvs::testing::counts_malloc()) {
    Eigen::MatrixXf m(64, 64);
    m.setZero();
    EXPECT_GE(ildvs::testing::allocation_count() - b, 1u);
    EXPECT_EQ(m.sum(), 0.0f);
  }
}

}  // namespace
}  // namespace ildvs::node
