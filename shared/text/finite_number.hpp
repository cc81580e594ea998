// A number the user typed (a command-line option, an item of a list): the whole text must be one finite
// number as std::stod reads it (leading white space, a sign, decimal or hexadecimal).
#pragma once

#include <cmath>
#include <cstddef>
#include <exception>
#include <optional>
#include <string>

namespace ildvs::text {

// nullopt when `text` is empty, is not a number up to its end, or is not finite.
inline std::optional<double> finite_number(const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || text.empty() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace ildvs::text
