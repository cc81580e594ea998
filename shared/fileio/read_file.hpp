// Reading a whole file into memory, for the parsers that take text (configuration, DBC, recordings).
#pragma once

#include <optional>
#include <string>

namespace ildvs::fileio {

// The file's bytes; nullopt when it cannot be opened (each caller names the file in its own error).
std::optional<std::string> read_file(const std::string& path);

}  // namespace ildvs::fileio
