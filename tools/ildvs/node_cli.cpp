#include "node_cli.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace ildvs::tools {

std::vector<int> parse_widths(const std::string& text, const std::string& option) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    int v = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (ec != std::errc() || end != item.data() + item.size() || v < 1 || v > 4096) {
      throw std::invalid_argument(option + " expects comma-separated widths in [1, 4096], got '" + text +
                                  "'");
    }
    out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument(option + " needs at least one hidden width");
  return out;
}

std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& option) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (ec != std::errc() || end != item.data() + item.size() || !std::isfinite(v)) {
      throw std::invalid_argument(option + ": '" + item + "' is not a finite number");
    }
    out.push_back(v);
  }
  if (out.size() != count) {
    throw std::invalid_argument(option + " expects " + std::to_string(count) +
                                " comma-separated numbers, got " + std::to_string(out.size()));
  }
  return out;
}

void print_rollout_errors(const std::vector<node::RolloutError>& errors) {
  double p = 0.0, a = 0.0;
  std::printf("open-loop rollouts from each demonstration's first sample, final pose error:\n");
  for (std::size_t i = 0; i < errors.size(); ++i) {
    std::printf("  demo %zu: %6.2f cm %6.2f deg (epsilon %.4f)\n", i, errors[i].position_cm,
                errors[i].angle_deg, errors[i].epsilon);
    p += errors[i].position_cm / static_cast<double>(errors.size());
    a += errors[i].angle_deg / static_cast<double>(errors.size());
  }
  std::printf("  mean:   %6.2f cm %6.2f deg\n", p, a);
}

}  // namespace ildvs::tools
