// What every fuzz target shares: the libFuzzer entry point's signature, and a reader that takes typed values
// off the front of the input (so one input drives several fields) and hands out the rest as text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace ildvs::fuzz {

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  // The next sizeof(T) bytes as a T (zero when the input ran out).
  template <typename T>
  T take() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v{};
    const std::size_t n = size_ < sizeof(T) ? size_ : sizeof(T);
    if (n > 0) std::memcpy(&v, data_, n);
    data_ += n;
    size_ -= n;
    return v;
  }
  // Up to `max` bytes as text, stopping after a NUL (which is dropped).
  std::string text(std::size_t max) {
    std::string s;
    while (size_ > 0 && s.size() < max) {
      const char c = static_cast<char>(*data_++);
      --size_;
      if (c == '\0') break;
      s.push_back(c);
    }
    return s;
  }
  std::string rest() { return text(size_); }
  const std::uint8_t* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
};

}  // namespace ildvs::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
