// The training objective of one iteration (docs/design.md §3.5): from each demonstration's sample t₀,
// integrate dx/dτ = n_θ(x) with fixed steps h = Δτ over a segment of S samples and take
//     L = ½ Σ_demos Σ_{k=1}^{S−1} ‖x̂_k − x_{t₀+k}‖²,
// and its exact gradient with respect to every network parameter: reverse-mode differentiation through the
// Euler or RK4 steps (discretise-then-differentiate, so it is the gradient of exactly the loss computed).
//
// Batching: the demonstrations are the columns of every product, and the weight gradients of all steps and
// stages are formed at the end as one matrix product per layer, which is where the time goes.
#pragma once

#include <span>
#include <vector>

#include "node/mlp.hpp"
#include "node/model.hpp"
#include "node/state_map.hpp"

namespace ildvs::node_train {

template <typename Scalar>
class SegmentLoss {
 public:
  using Matrix =
      Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;  // column-major: one sample per column
  using Trajectory = Eigen::Matrix<Scalar, node::kStateSize, Eigen::Dynamic>;

  // Buffers for `batch` demonstrations, segments of `segment_length` samples (≥ 2), network widths `sizes`.
  SegmentLoss(const std::vector<int>& sizes, int batch, int segment_length, node::OdeMethod method);

  // The loss of the segments starting at t0 of each trajectory in `demos` (exactly `batch` of them, each with
  // at least t0 + segment_length samples). When `gradient` is given (same widths as `params`) it is
  // overwritten with dL/dθ. When `start_offset` is given (kStateSize × batch), the integration starts from
  // x_{t0} + offset instead of x_{t0}, the targets stay the demonstrations' samples (noise augmentation).
  Scalar evaluate(const node::MlpParams<Scalar>& params, std::span<const Trajectory* const> demos, int t0,
                  Scalar h, node::MlpParams<Scalar>* gradient, const Matrix* start_offset = nullptr);

  int batch() const { return batch_; }
  int segment_length() const { return segment_; }
  node::OdeMethod method() const { return method_; }

 private:
  // Network forward on evaluation slot e (columns e·B … e·B + B − 1); input already in act_[0].
  void forward(const node::MlpParams<Scalar>& p, int e);
  // Vector–Jacobian product at slot e: cotangent `c` of the rates; stores every layer's output cotangent in
  // delta_ and, if `input_cotangent` is given, writes Jᵀc there.
  void backward(const node::MlpParams<Scalar>& p, int e, const Matrix& c, Matrix* input_cotangent);
  auto slot(Matrix& m, int e) { return m.middleCols(static_cast<Eigen::Index>(e) * batch_, batch_); }
  Scalar* slot_data(Matrix& m, int e);
  const Scalar* transposed(int l) const;

  std::vector<int> sizes_;
  int batch_;
  int segment_;
  node::OdeMethod method_;
  int stages_;
  int layers_;
  std::vector<Matrix> act_;  // act_[0]: inputs; act_[l]: output of layer l − 1 (ReLU'd; the rates for l = L)
  std::vector<Matrix> delta_;  // delta_[l]: dL/d(pre-activation output of layer l − 1), l = 1 … L
  Matrix states_;              // x̂_k, k = 0 … S − 1
  std::vector<typename node::MlpParams<Scalar>::Matrix>
      transposed_;  // Wᵀ of narrow-input layers, refreshed per call
  Matrix adjoint_, cot_, stage_grad_[4], grad_in_, tmp_;
};

extern template class SegmentLoss<float>;
extern template class SegmentLoss<double>;

}  // namespace ildvs::node_train
