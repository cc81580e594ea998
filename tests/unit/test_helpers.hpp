// Deterministic random inputs for the core's property tests.
#pragma once

#include <random>

#include "core/camera.hpp"
#include "core/so3.hpp"
#include "core/types.hpp"

namespace ildvs::test {

class Random {
 public:
  explicit Random(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  template <int Rows, int Cols>
  Eigen::Matrix<double, Rows, Cols> matrix(double lo = -1.0, double hi = 1.0) {
    Eigen::Matrix<double, Rows, Cols> m;
    for (int i = 0; i < Rows; ++i) {
      for (int j = 0; j < Cols; ++j)
        m(i, j) = uniform(lo, hi);
    }
    return m;
  }

  // A unit vector uniformly on the sphere.
  Eigen::Vector3d direction() {
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Vector3d v(n(rng_), n(rng_), n(rng_));
    return v.normalized();
  }

  // A rotation of angle in [0, max_angle_rad] about a random axis.
  Eigen::Quaterniond rotation(double max_angle_rad) {
    return from_rotation_vector(uniform(0.0, max_angle_rad) * direction());
  }

  Eigen::Quaterniond any_rotation() {
    std::normal_distribution<double> n(0.0, 1.0);
    return Eigen::Quaterniond(n(rng_), n(rng_), n(rng_), n(rng_)).normalized();
  }

 private:
  std::mt19937 rng_;
};

inline CameraIntrinsics test_camera() {
  return {600.0, 610.0, 320.0, 240.0, 640, 480};
}

}  // namespace ildvs::test
