#include "config/yaml_print.hpp"

#include <sstream>

namespace ildvs::config {

void start_config_text(YAML::Emitter& out) {
  out.SetDoublePrecision(15);
}

std::vector<double> as_list(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

std::vector<double> as_list(const Eigen::Quaterniond& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

void emit_pose(YAML::Emitter& out, std::string_view key, const Pose& pose) {
  out << YAML::Key << std::string(key) << YAML::Value << YAML::BeginMap << YAML::Key << "position_m"
      << YAML::Value << YAML::Flow << as_list(pose.position) << YAML::Key << "quaternion_wxyz" << YAML::Value
      << YAML::Flow << as_list(pose.orientation) << YAML::EndMap;
}

std::string config_text(const YAML::Emitter& out, const std::string& header) {
  std::ostringstream text;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);)
    text << "# " << line << "\n";
  text << out.c_str() << "\n";
  return text.str();
}

}  // namespace ildvs::config
