// The dense-layer kernels against Eigen's products, over shapes that exercise every vector/tail/block path.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "node/dense.hpp"

namespace ildvs::node {
namespace {

template <typename S>
using RowMat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <typename S>
using ColMat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

template <typename S>
double rel(const ColMat<S>& a, const ColMat<S>& b) {
  return static_cast<double>((a - b).norm() / std::max<S>(b.norm(), S(1e-30)));
}

template <typename S>
void check_shapes(double tolerance) {
  for (const int out : {1, 3, 10, 17, 64, 256}) {
    for (const int in : {1, 7, 10, 33, 256}) {
      const RowMat<S> w = RowMat<S>::Random(out, in);
      const ColMat<S> b = ColMat<S>::Random(out, 1);
      for (const int batch : {1, 2, 3, 4, 5, 9}) {
        const ColMat<S> x = ColMat<S>::Random(in, batch);
        ColMat<S> y(out, batch);
        dense::forward(w.data(), b.data(), out, in, x.data(), batch, y.data(), false);
        ColMat<S> ref = w * x;
        ref.colwise() += b.col(0);
        EXPECT_LT(rel<S>(y, ref), tolerance) << "forward " << out << "x" << in << " batch " << batch;
        dense::forward(w.data(), b.data(), out, in, x.data(), batch, y.data(), true);
        EXPECT_LT(rel<S>(y, ColMat<S>(ref.cwiseMax(S(0)))), tolerance) << "forward relu";

        const ColMat<S> d = ColMat<S>::Random(out, batch);
        const ColMat<S> mask = ColMat<S>::Random(in, batch);
        ColMat<S> g(in, batch);
        dense::backward(w.data(), out, in, d.data(), batch, nullptr, g.data());
        const ColMat<S> gref = w.transpose() * d;
        EXPECT_LT(rel<S>(g, gref), tolerance) << "backward " << out << "x" << in << " batch " << batch;
        dense::backward(w.data(), out, in, d.data(), batch, mask.data(), g.data());
        const ColMat<S> masked = (mask.array() > S(0)).select(gref, S(0));
        EXPECT_LT(rel<S>(g, masked), tolerance) << "backward masked";

        // The same products from the transposed weights (the narrow-input layers' path).
        const RowMat<S> wt = w.transpose();
        dense::forward_transposed(wt.data(), b.data(), out, in, x.data(), batch, y.data(), true);
        EXPECT_LT(rel<S>(y, ColMat<S>(ref.cwiseMax(S(0)))), tolerance)
            << "forward_transposed " << out << "x" << in;
        dense::backward_transposed(wt.data(), out, in, d.data(), batch, mask.data(), g.data());
        EXPECT_LT(rel<S>(g, masked), tolerance) << "backward_transposed " << out << "x" << in;
      }
      for (const int n : {1, 5, 116}) {
        const ColMat<S> d = ColMat<S>::Random(out, n);
        const ColMat<S> x = ColMat<S>::Random(in, n);
        RowMat<S> dw(out, in);
        ColMat<S> db(out, 1);
        dense::weight_gradient(d.data(), out, x.data(), in, n, dw.data(), db.data());
        EXPECT_LT(rel<S>(ColMat<S>(dw), ColMat<S>(d * x.transpose())), tolerance)
            << "dW " << out << "x" << in;
        EXPECT_LT(rel<S>(db, ColMat<S>(d.rowwise().sum())), tolerance) << "db";
      }
    }
  }
}

TEST(DenseKernels, FloatMatchesEigen) {
  check_shapes<float>(1e-5);
}
TEST(DenseKernels, DoubleMatchesEigen) {
  check_shapes<double>(1e-13);
}

TEST(DenseKernels, ReluLetsNanThrough) {
  const RowMat<float> w = RowMat<float>::Ones(3, 2);
  const ColMat<float> b = ColMat<float>::Zero(3, 1);
  ColMat<float> x(2, 1);
  x << std::numeric_limits<float>::quiet_NaN(), 1.0f;
  ColMat<float> y(3, 1);
  dense::forward(w.data(), b.data(), 3, 2, x.data(), 1, y.data(), true);
  EXPECT_TRUE(std::isnan(y(0)));  // a NaN must reach the integrator's check, not vanish in a ReLU
}

}  // namespace
}  // namespace ildvs::node
