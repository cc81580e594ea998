#include "vision/tensor_view.hpp"

#include <stdexcept>

namespace ildvs::vision {

std::size_t TensorView::count() const {
  std::size_t n = dims > 0 ? 1 : 0;
  for (int i = 0; i < dims; ++i)
    n *= static_cast<std::size_t>(size(i));
  return n;
}

std::string TensorView::shape_text() const {
  std::string s;
  for (int i = 0; i < dims; ++i)
    s += (i ? "x" : "") + std::to_string(size(i));
  return s.empty() ? "scalar" : s;
}

TensorView make_tensor_view(std::span<const float> data, std::initializer_list<int> shape) {
  if (shape.size() > 4) throw std::invalid_argument("tensor view: more than 4 dimensions");
  TensorView t;
  t.data = data;
  t.dims = static_cast<int>(shape.size());
  std::size_t i = 0;
  for (int d : shape) {
    if (d < 0) throw std::invalid_argument("tensor view: negative dimension");
    t.shape[i++] = d;
  }
  if (t.count() != data.size()) {
    throw std::invalid_argument("tensor view: shape " + t.shape_text() + " holds " +
                                std::to_string(t.count()) + " values, data has " +
                                std::to_string(data.size()));
  }
  return t;
}

}  // namespace ildvs::vision
