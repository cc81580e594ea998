#include "node_train/adam.hpp"

#include <Eigen/Core>
#include <cmath>

namespace ildvs::node_train {

Adam::Adam(std::size_t n, AdamOptions options) : o_(options), m_(n, 0.0f), v_(n, 0.0f) {}

void Adam::begin_step(double learning_rate_scale) {
  ++t_;
  const double bias1 = 1.0 - std::pow(o_.beta1, static_cast<double>(t_));
  const double bias2 = 1.0 - std::pow(o_.beta2, static_cast<double>(t_));
  step_size_ = static_cast<float>(o_.learning_rate * learning_rate_scale / bias1);
  bias2_sqrt_ = static_cast<float>(std::sqrt(bias2));
}

void Adam::update(float* params, const float* g, std::size_t begin, std::size_t end) {
  // Eigen arrays so sqrt and division vectorise; element-wise, so any split of [begin, end) gives the same
  // result.
  const auto n = static_cast<Eigen::Index>(end - begin);
  Eigen::Map<Eigen::ArrayXf> p(params + begin, n), m(m_.data() + begin, n), v(v_.data() + begin, n);
  const Eigen::Map<const Eigen::ArrayXf> grad(g + begin, n);
  const float b1 = static_cast<float>(o_.beta1), b2 = static_cast<float>(o_.beta2);
  const float eps = static_cast<float>(o_.epsilon);
  m = b1 * m + (1.0f - b1) * grad;
  v = b2 * v + (1.0f - b2) * grad.square();
  p -= step_size_ * m / (v.sqrt() / bias2_sqrt_ + eps);
}

}  // namespace ildvs::node_train
