#include "config/config_location.hpp"

#include <filesystem>
#include <fstream>

namespace ildvs::config {
namespace {

namespace fs = std::filesystem;

// `ildvs_SOURCE_DIR:STATIC=/path` of a CMakeCache.txt (project(ildvs) writes it); empty when absent.
std::string cached_source_dir(const fs::path& cache) {
  std::ifstream in(cache);
  const std::string prefix = "ildvs_SOURCE_DIR:STATIC=";
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, prefix.size(), prefix) == 0) return line.substr(prefix.size());
  }
  return {};
}

}  // namespace

std::string self_executable(const std::string& fallback) {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fallback : p.string();
}

std::string installed_config_dir() {
  return ILDVS_CONFIG_DIR;
}

std::string source_tree_of(const std::string& executable) {
  std::error_code ec;
  for (fs::path dir = fs::path(executable).parent_path(); !dir.empty(); dir = dir.parent_path()) {
    const fs::path cache = dir / "CMakeCache.txt";
    if (fs::is_regular_file(cache, ec)) return cached_source_dir(cache);  // the innermost build tree decides
    if (dir == dir.root_path()) break;
  }
  return {};
}

std::string config_dir() {
  const std::string source = source_tree_of(self_executable(""));
  std::error_code ec;
  if (!source.empty() && fs::is_directory(fs::path(source) / "config", ec)) return source + "/config";
  return installed_config_dir();
}

}  // namespace ildvs::config
