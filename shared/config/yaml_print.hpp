// Writing a schema's effective configuration back as YAML its reader accepts: numbers in their shortest
// faithful text, vectors and quaternions as flow lists in the order the reader takes them, a header comment.
// Each schema's printer is built from these and from the same EnumName tables (names/enum_names.hpp) its
// reader uses.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace ildvs::config {

// Sets the emitter up for config text (15 significant digits: 0.1 stays 0.1, and a value read from a file
// written so prints to the same text again).
void start_config_text(YAML::Emitter& out);

// [x, y, z] and [w, x, y, z], the order Node::vector3 and Node::unit_quaternion read.
std::vector<double> as_list(const Eigen::Vector3d& v);
std::vector<double> as_list(const Eigen::Quaterniond& q);

// `key: {position_m: [...], quaternion_wxyz: [...]}`, what Node::pose reads.
void emit_pose(YAML::Emitter& out, std::string_view key, const Pose& pose);

// The emitter's text after `header` (each line prefixed with "# "), ending in a newline.
std::string config_text(const YAML::Emitter& out, const std::string& header);

}  // namespace ildvs::config
