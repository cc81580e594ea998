// Writes Darknet .weights files for tests and benchmarks: major, minor, revision (int32), images seen (int64
// for version >= 0.2), then per convolutional layer: biases[filters], and with batch norm scales, rolling
// means and variances [filters] each, then weights[filters * channels * size * size].
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <vector>

namespace ildvs::perception {

struct DarknetConv {
  int filters = 0;
  int channels = 0;  // input channels
  int size = 1;      // kernel size
  bool batch_norm = false;
  std::vector<float> biases;  // empty: zeros
};

// Weights are drawn from N(0, weight_scale) (0: all zero, for layers whose output only the biases decide).
inline void write_darknet_weights(const std::filesystem::path& path, const std::vector<DarknetConv>& layers,
                                  float weight_scale = 0.0f, unsigned seed = 1) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  const auto put = [&](const std::vector<float>& v) {
    out.write(reinterpret_cast<const char*>(v.data()),
              static_cast<std::streamsize>(v.size() * sizeof(float)));
  };
  const std::int32_t header[3] = {0, 2, 0};
  const std::int64_t seen = 0;
  out.write(reinterpret_cast<const char*>(header), sizeof header);
  out.write(reinterpret_cast<const char*>(&seen), sizeof seen);
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, weight_scale > 0.0f ? weight_scale : 1.0f);
  for (const DarknetConv& l : layers) {
    const auto n = static_cast<std::size_t>(l.filters);
    put(l.biases.empty() ? std::vector<float>(n, 0.0f) : l.biases);
    if (l.batch_norm) {
      put(std::vector<float>(n, 1.0f));  // scales
      put(std::vector<float>(n, 0.0f));  // rolling mean
      put(std::vector<float>(n, 1.0f));  // rolling variance
    }
    std::vector<float> w(n * static_cast<std::size_t>(l.channels * l.size * l.size), 0.0f);
    if (weight_scale > 0.0f) {
      for (float& x : w)
        x = normal(rng);
    }
    put(w);
  }
}

}  // namespace ildvs::perception
