// The NODE model a closed-loop command needs (`ildvs demo`, `ildvs evaluate`): used when it loads, trained
// by this executable's `ildvs train` when it is missing or cannot be used (an older file format, a torn
// file), saying which.
#pragma once

#include <string>

namespace ildvs::tools {

// Empty when `model` is ready; otherwise what went wrong, with the training log's tail.
std::string ensure_model(const std::string& model, const std::string& demos_file,
                         const std::string& log_path);

}  // namespace ildvs::tools
