// The NODE's network n_θ: a multilayer perceptron with ReLU on the hidden layers and a linear output layer
// (docs/design.md §3.5: 10→256→256→10 by default, widths configurable).
//
// Parameters live in one contiguous buffer in a fixed order, layer by layer: W_l (out × in, row-major, the
// layout of PyTorch's Linear.weight) then b_l. The model file, the optimiser and the PyTorch comparison all
// use this order.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "node/dense.hpp"

namespace ildvs::node {

template <typename Scalar>
class MlpParams {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixMap = Eigen::Map<Matrix>;
  using ConstMatrixMap = Eigen::Map<const Matrix>;
  using VectorMap = Eigen::Map<Vector>;
  using ConstVectorMap = Eigen::Map<const Vector>;

  MlpParams() = default;
  // Zero parameters for layer widths sizes[0] → sizes[1] → … → sizes.back(). Throws std::invalid_argument
  // when fewer than two widths are given or one is not positive.
  explicit MlpParams(std::vector<int> sizes) : sizes_(std::move(sizes)) {
    if (sizes_.size() < 2) throw std::invalid_argument("an MLP needs at least an input and an output width");
    std::size_t offset = 0;
    for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
      if (sizes_[l] <= 0 || sizes_[l + 1] <= 0) throw std::invalid_argument("MLP widths must be positive");
      weight_offsets_.push_back(offset);
      offset += static_cast<std::size_t>(sizes_[l]) * static_cast<std::size_t>(sizes_[l + 1]);
      bias_offsets_.push_back(offset);
      offset += static_cast<std::size_t>(sizes_[l + 1]);
    }
    data_.assign(offset, Scalar(0));
  }

  const std::vector<int>& sizes() const { return sizes_; }
  int layer_count() const { return static_cast<int>(sizes_.size()) - 1; }
  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }
  // Total number of parameters.
  std::size_t size() const { return data_.size(); }

  Scalar* data() { return data_.data(); }
  const Scalar* data() const { return data_.data(); }
  // Aligned storage: Eigen's kernels then take the same path (and summation order) on every run.
  using Storage = std::vector<Scalar, Eigen::aligned_allocator<Scalar>>;
  Storage& values() { return data_; }
  const Storage& values() const { return data_; }

  MatrixMap weight(int l) { return {data_.data() + weight_offsets_[l], sizes_[l + 1], sizes_[l]}; }
  ConstMatrixMap weight(int l) const { return {data_.data() + weight_offsets_[l], sizes_[l + 1], sizes_[l]}; }
  VectorMap bias(int l) { return {data_.data() + bias_offsets_[l], sizes_[l + 1]}; }
  ConstVectorMap bias(int l) const { return {data_.data() + bias_offsets_[l], sizes_[l + 1]}; }

  void set_zero() { std::fill(data_.begin(), data_.end(), Scalar(0)); }

  template <typename Other>
  MlpParams<Other> cast() const {
    MlpParams<Other> out(sizes_);
    for (std::size_t i = 0; i < data_.size(); ++i)
      out.data()[i] = static_cast<Other>(data_[i]);
    return out;
  }

 private:
  std::vector<int> sizes_;
  std::vector<std::size_t> weight_offsets_;
  std::vector<std::size_t> bias_offsets_;
  Storage data_;
};

// "10-256-256-10".
std::string describe_sizes(const std::vector<int>& sizes);

// Evaluates layer l on a batch of `batch` contiguous columns: out = W·in + b, then ReLU unless it is the
// output layer. Allocation-free (node/dense.hpp). `transposed`, when given, is Wᵀ (in × out, row-major), used
// for layers with fewer than dense::kTransposedBelowInputs inputs.
template <typename Scalar>
void mlp_layer_forward(const MlpParams<Scalar>& p, int l, const Scalar* in, int batch, Scalar* out,
                       const Scalar* transposed = nullptr) noexcept {
  const int n_out = p.sizes()[l + 1], n_in = p.sizes()[l];
  const bool relu = l + 1 < p.layer_count();
  if (transposed && n_in < dense::kTransposedBelowInputs) {
    dense::forward_transposed(transposed, p.bias(l).data(), n_out, n_in, in, batch, out, relu);
  } else {
    dense::forward(p.weight(l).data(), p.bias(l).data(), n_out, n_in, in, batch, out, relu);
  }
}

// Wᵀ of every layer with fewer than dense::kTransposedBelowInputs inputs (empty for the others), row-major.
template <typename Scalar>
void transpose_narrow_layers(
    const MlpParams<Scalar>& p,
    std::vector<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>& out) {
  out.resize(static_cast<std::size_t>(p.layer_count()));
  for (int l = 0; l < p.layer_count(); ++l) {
    if (p.sizes()[l] < dense::kTransposedBelowInputs) {
      out[static_cast<std::size_t>(l)] = p.weight(l).transpose();
    } else {
      out[static_cast<std::size_t>(l)].resize(0, 0);
    }
  }
}

// The network on one input vector with every intermediate buffer allocated once, at construction: the control
// thread calls it every period.
class MlpEvaluator {
 public:
  explicit MlpEvaluator(const MlpParams<float>& params);

  // n_θ(x). The returned reference stays valid until the next call.
  const Eigen::VectorXf& operator()(const Eigen::VectorXf& x) noexcept;

  const MlpParams<float>& params() const { return params_; }

 private:
  MlpParams<float> params_;
  std::vector<MlpParams<float>::Matrix> transposed_;  // Wᵀ of narrow-input layers
  std::vector<Eigen::VectorXf> activations_;          // activations_[l]: output of layer l
};

}  // namespace ildvs::node
