// A read-only view of a dense float tensor (row-major, up to 4 dimensions): what a DNN backend hands the
// decoders, without tying the decoders to that backend's matrix type.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>

namespace ildvs::vision {

struct TensorView {
  std::span<const float> data;
  std::array<int, 4> shape{};
  int dims = 0;

  int size(int axis) const { return shape[static_cast<std::size_t>(axis)]; }
  std::size_t count() const;
  // "1x84x8400"
  std::string shape_text() const;
};

// Throws std::invalid_argument when the shape's element count differs from data.size() or a dimension is
// negative.
TensorView make_tensor_view(std::span<const float> data, std::initializer_list<int> shape);

}  // namespace ildvs::vision
