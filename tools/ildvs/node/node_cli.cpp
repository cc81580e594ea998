#include "node/node_cli.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace ildvs::tools {

namespace {

// "a,b,c" → {"a", "b", "c"}, each parsed with from_chars; throws std::invalid_argument with `what` on a bad
// item.
template <typename T>
std::vector<T> parse_list(const std::string& text, const std::string& what) {
  std::vector<T> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    T v{};
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (ec != std::errc() || end != item.data() + item.size())
      throw std::invalid_argument(what + "'" + item + "'");
    out.push_back(v);
  }
  return out;
}

}  // namespace

std::string task_name(const std::string& csv) {
  std::string stem = std::filesystem::path(csv).stem().string();
  const std::string suffix = "_train";
  if (stem.size() > suffix.size() && stem.ends_with(suffix)) stem.resize(stem.size() - suffix.size());
  return stem;
}

std::vector<int> parse_widths(const std::string& text, const std::string& option) {
  const auto widths = parse_list<int>(text, option + " expects comma-separated widths, got ");
  if (widths.empty()) throw std::invalid_argument(option + " needs at least one hidden width");
  for (const int w : widths) {
    if (w < 1 || w > 4096) throw std::invalid_argument(option + ": widths must be in [1, 4096], got " + text);
  }
  return widths;
}

std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& option) {
  const auto values = parse_list<double>(text, option + ": not a number: ");
  for (const double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument(option + ": non-finite value in '" + text + "'");
  }
  if (values.size() != count) {
    throw std::invalid_argument(option + " expects " + std::to_string(count) +
                                " comma-separated numbers, got " + std::to_string(values.size()));
  }
  return values;
}

void print_rollout_errors(const std::vector<node_train::RolloutError>& errors) {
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
