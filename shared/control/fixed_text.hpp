// A bounded, allocation-free text buffer for reasons the RT thread writes into status ("feature age 0.31 s >
// 0.1 s"). std::to_chars formats numbers without locale or heap; text that does not fit is cut at the bound.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace ildvs::control {

template <std::size_t N>
class FixedText {
  static_assert(N >= 2);

 public:
  FixedText() = default;
  FixedText(std::string_view s) { append(s); }  // NOLINT(google-explicit-constructor): texts are built inline

  FixedText& append(std::string_view s) noexcept {
    const std::size_t n = std::min(s.size(), N - 1 - size_);
    std::copy_n(s.data(), n, buf_.data() + size_);
    size_ += n;
    buf_[size_] = '\0';
    return *this;
  }
  // Fixed notation with `precision` decimals.
  FixedText& append(double v, int precision) noexcept {
    std::array<char, 64> tmp{};
    const auto r = std::to_chars(tmp.data(), tmp.data() + tmp.size(), v, std::chars_format::fixed, precision);
    if (r.ec == std::errc())
      return append(std::string_view(tmp.data(), static_cast<std::size_t>(r.ptr - tmp.data())));
    return append("?");
  }
  FixedText& append_int(std::int64_t v) noexcept {
    std::array<char, 24> tmp{};
    const auto r = std::to_chars(tmp.data(), tmp.data() + tmp.size(), v);
    return append(std::string_view(tmp.data(), static_cast<std::size_t>(r.ptr - tmp.data())));
  }

  void clear() noexcept {
    size_ = 0;
    buf_[0] = '\0';
  }
  std::string_view view() const noexcept { return {buf_.data(), size_}; }
  const char* c_str() const noexcept { return buf_.data(); }
  bool empty() const noexcept { return size_ == 0; }

 private:
  std::array<char, N> buf_{};
  std::size_t size_ = 0;
};

using ReasonText = FixedText<128>;

}  // namespace ildvs::control
