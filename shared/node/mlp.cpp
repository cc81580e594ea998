#include "node/mlp.hpp"

namespace ildvs::node {

std::string describe_sizes(const std::vector<int>& sizes) {
  std::string s;
  for (std::size_t i = 0; i < sizes.size(); ++i)
    s += (i ? "-" : "") + std::to_string(sizes[i]);
  return s;
}

MlpEvaluator::MlpEvaluator(const MlpParams<float>& params) : params_(params) {
  transpose_narrow_layers(params_, transposed_);
  for (int l = 0; l < params_.layer_count(); ++l) {
    activations_.emplace_back(Eigen::VectorXf::Zero(params_.sizes()[l + 1]));
  }
}

const Eigen::VectorXf& MlpEvaluator::operator()(const Eigen::VectorXf& x) noexcept {
  auto wt = [&](int l) {
    return transposed_[static_cast<std::size_t>(l)].size() ? transposed_[l].data() : nullptr;
  };
  mlp_layer_forward(params_, 0, x.data(), 1, activations_[0].data(), wt(0));
  for (int l = 1; l < params_.layer_count(); ++l) {
    mlp_layer_forward(params_, l, activations_[l - 1].data(), 1, activations_[l].data(), wt(l));
  }
  return activations_.back();
}

}  // namespace ildvs::node
