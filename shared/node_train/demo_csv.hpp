// Demonstration files (docs/design.md §4.3): CSV with a header naming the columns
//   demo, step, bbox_xmin, bbox_ymin, bbox_xmax, bbox_ymax, px_cm, py_cm, pz_cm, qw, qx, qy, qz
// in any order (other columns are ignored). Boxes are normalised to [0, 1] of the image, positions are
// centimetres in the robot base frame, quaternions (w, x, y, z) unit. Rows of one demonstration are
// contiguous with steps 0, 1, 2, …; every demonstration has the same number of samples.
#pragma once

#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace ildvs::node_train {

struct DemoSample {
  Eigen::Vector4d bbox_normalised =
      Eigen::Vector4d::Zero();                           // x_min, y_min, x_max, y_max as fractions of W, H
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // base frame, metres (converted from the file's cm)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // unit (normalised after validation)
};

struct Demonstration {
  long id = 0;                 // the file's demo column
  std::size_t first_line = 0;  // 1-based line of its first sample, for messages
  std::vector<DemoSample> samples;
};

struct DemoSet {
  std::string source;  // the file it came from
  std::vector<Demonstration> demos;
  std::size_t samples_per_demo() const { return demos.empty() ? 0 : demos.front().samples.size(); }
};

// A demonstration file that cannot be used; the message starts with "file:line:column:" (column 1-based, in
// characters) or "file:line:" and names the CSV column.
class DemoFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Quaternion norms further than this from 1 are rejected (the shipped recordings are unit to a few 1e-6).
inline constexpr double kUnitQuaternionTolerance = 1e-3;

DemoSet parse_demo_csv(std::istream& in, const std::string& source);
DemoSet load_demo_csv(
    const std::string& path);  // throws DemoFormatError (also when the file cannot be opened)

}  // namespace ildvs::node_train
