#include "fileio/read_file.hpp"

#include <fstream>
#include <sstream>

namespace ildvs::fileio {

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

}  // namespace ildvs::fileio
