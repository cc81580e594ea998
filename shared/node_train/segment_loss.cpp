#include "node_train/segment_loss.hpp"

#include <stdexcept>

namespace ildvs::node_train {

template <typename Scalar>
SegmentLoss<Scalar>::SegmentLoss(const std::vector<int>& sizes, int batch, int segment_length,
                                 node::OdeMethod method)
    : sizes_(sizes),
      batch_(batch),
      segment_(segment_length),
      method_(method),
      stages_(method == node::OdeMethod::euler ? 1 : 4),
      layers_(static_cast<int>(sizes.size()) - 1) {
  if (batch < 1 || segment_length < 2)
    throw std::invalid_argument("segment loss needs batch ≥ 1 and ≥ 2 samples");
  if (sizes.size() < 2 || sizes.front() != node::kStateSize || sizes.back() != node::kStateSize) {
    throw std::invalid_argument("NODE network must map the state to its rate, has " +
                                node::describe_sizes(sizes));
  }
  const Eigen::Index cols = static_cast<Eigen::Index>(segment_length - 1) * stages_ * batch;
  for (int l = 0; l <= layers_; ++l)
    act_.emplace_back(Matrix::Zero(sizes[l], cols));
  delta_.emplace_back();  // no cotangent slot for the input
  for (int l = 1; l <= layers_; ++l)
    delta_.emplace_back(Matrix::Zero(sizes[l], cols));
  states_ = Matrix::Zero(node::kStateSize, static_cast<Eigen::Index>(segment_length) * batch);
  for (Matrix* m : {&adjoint_, &cot_, &grad_in_, &tmp_})
    *m = Matrix::Zero(node::kStateSize, batch);
  for (Matrix& m : stage_grad_)
    m = Matrix::Zero(node::kStateSize, batch);
}

template <typename Scalar>
Scalar* SegmentLoss<Scalar>::slot_data(Matrix& m, int e) {
  return m.data() + static_cast<Eigen::Index>(e) * batch_ * m.rows();
}

template <typename Scalar>
const Scalar* SegmentLoss<Scalar>::transposed(int l) const {
  const auto& t = transposed_[static_cast<std::size_t>(l)];
  return t.size() ? t.data() : nullptr;
}

template <typename Scalar>
void SegmentLoss<Scalar>::forward(const node::MlpParams<Scalar>& p, int e) {
  for (int l = 0; l < layers_; ++l) {
    node::mlp_layer_forward(p, l, slot_data(act_[l], e), batch_, slot_data(act_[l + 1], e), transposed(l));
  }
}

template <typename Scalar>
void SegmentLoss<Scalar>::backward(const node::MlpParams<Scalar>& p, int e, const Matrix& c,
                                   Matrix* input_cotangent) {
  slot(delta_[layers_], e) = c;
  // Through layer l (W_l: act_[l] → act_[l+1]) and, for l ≥ 1, the ReLU that produced act_[l]: ReLU'(z) =
  // [act > 0].
  auto through = [&](int l, const Scalar* mask, Scalar* out) {
    if (const Scalar* wt = transposed(l)) {
      node::dense::backward_transposed(wt, sizes_[l + 1], sizes_[l], slot_data(delta_[l + 1], e), batch_,
                                       mask, out);
    } else {
      node::dense::backward(p.weight(l).data(), sizes_[l + 1], sizes_[l], slot_data(delta_[l + 1], e), batch_,
                            mask, out);
    }
  };
  for (int l = layers_ - 1; l >= 1; --l)
    through(l, slot_data(act_[l], e), slot_data(delta_[l], e));
  if (input_cotangent) through(0, nullptr, input_cotangent->data());
}

template <typename Scalar>
Scalar SegmentLoss<Scalar>::evaluate(const node::MlpParams<Scalar>& p,
                                     std::span<const Trajectory* const> demos, int t0, Scalar h,
                                     node::MlpParams<Scalar>* gradient, const Matrix* start_offset) {
  if (static_cast<int>(demos.size()) != batch_) throw std::invalid_argument("segment loss: wrong batch size");
  if (p.sizes() != sizes_) {
    throw std::invalid_argument("segment loss: network does not match the buffers");
  }
  node::transpose_narrow_layers(p, transposed_);
  for (int b = 0; b < batch_; ++b) {
    if (t0 < 0 || t0 + segment_ > demos[b]->cols())
      throw std::invalid_argument("segment loss: t0 out of range");
    states_.col(b) = demos[b]->col(t0);
  }
  if (start_offset) {
    if (start_offset->rows() != node::kStateSize || start_offset->cols() != batch_)
      throw std::invalid_argument("segment loss: start offset must be one state per demonstration");
    states_.leftCols(batch_) += *start_offset;
  }
  const int steps = segment_ - 1;
  auto state = [&](int k) { return states_.middleCols(static_cast<Eigen::Index>(k) * batch_, batch_); };
  Matrix& rates = act_[layers_];
  const Scalar half = Scalar(0.5) * h;

  // Forward: the segment, keeping every stage's activations.
  for (int k = 0; k < steps; ++k) {
    if (method_ == node::OdeMethod::euler) {
      slot(act_[0], k) = state(k);
      forward(p, k);
      state(k + 1) = state(k) + h * slot(rates, k);
    } else {
      const int e = 4 * k;
      slot(act_[0], e) = state(k);
      forward(p, e);
      slot(act_[0], e + 1) = state(k) + half * slot(rates, e);
      forward(p, e + 1);
      slot(act_[0], e + 2) = state(k) + half * slot(rates, e + 1);
      forward(p, e + 2);
      slot(act_[0], e + 3) = state(k) + h * slot(rates, e + 2);
      forward(p, e + 3);
      state(k + 1) = state(k) + (h / Scalar(6)) * (slot(rates, e) + Scalar(2) * slot(rates, e + 1) +
                                                   Scalar(2) * slot(rates, e + 2) + slot(rates, e + 3));
    }
  }
  Scalar loss = 0;
  for (int b = 0; b < batch_; ++b) {
    for (int k = 1; k < segment_; ++k) {
      loss += (states_.col(static_cast<Eigen::Index>(k) * batch_ + b) - demos[b]->col(t0 + k)).squaredNorm();
    }
  }
  loss *= Scalar(0.5);
  if (!gradient) return loss;

  // Reverse: adjoint_ = dL/dx̂_{k+1} carried backwards through the steps.
  adjoint_.setZero();
  for (int k = steps - 1; k >= 0; --k) {
    for (int b = 0; b < batch_; ++b) {
      adjoint_.col(b) +=
          states_.col(static_cast<Eigen::Index>(k + 1) * batch_ + b) - demos[b]->col(t0 + k + 1);
    }
    const bool need_input = k > 0;  // dL/dx̂_0 is not needed: x̂_0 is data
    if (method_ == node::OdeMethod::euler) {
      // x_{k+1} = x_k + h·f(x_k)
      cot_ = h * adjoint_;
      backward(p, k, cot_, need_input ? &grad_in_ : nullptr);
      if (need_input) adjoint_ += grad_in_;
    } else {
      // x_{k+1} = x + h/6 (k1 + 2k2 + 2k3 + k4), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3).
      const int e = 4 * k;
      const Scalar sixth = h / Scalar(6), third = h / Scalar(3);
      cot_ = sixth * adjoint_;
      backward(p, e + 3, cot_, &stage_grad_[3]);
      cot_ = third * adjoint_ + h * stage_grad_[3];
      backward(p, e + 2, cot_, &stage_grad_[2]);
      cot_ = third * adjoint_ + half * stage_grad_[2];
      backward(p, e + 1, cot_, &stage_grad_[1]);
      cot_ = sixth * adjoint_ + half * stage_grad_[1];
      backward(p, e, cot_, need_input ? &stage_grad_[0] : nullptr);
      if (need_input) adjoint_ += stage_grad_[0] + stage_grad_[1] + stage_grad_[2] + stage_grad_[3];
    }
  }
  // Weight gradients of all steps, stages and demonstrations at once.
  for (int l = 0; l < layers_; ++l) {
    node::dense::weight_gradient(delta_[l + 1].data(), sizes_[l + 1], act_[l].data(), sizes_[l],
                                 static_cast<int>(act_[l].cols()), gradient->weight(l).data(),
                                 gradient->bias(l).data());
  }
  return loss;
}

template class SegmentLoss<float>;
template class SegmentLoss<double>;

}  // namespace ildvs::node_train
