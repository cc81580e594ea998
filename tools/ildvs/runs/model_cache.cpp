#include "runs/model_cache.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "config/config_location.hpp"
#include "node/model.hpp"
#include "runs/live_run.hpp"
#include "runs/supervised_process.hpp"

namespace ildvs::tools {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string ensure_model(const std::string& model, const std::string& demos_file,
                         const std::string& log_path) {
  if (fs::exists(model)) {
    try {
      (void)node::load_model(model);
      return {};
    } catch (const node::ModelFormatError& e) {
      std::fprintf(stderr, "ildvs: the NODE model cannot be used (%s): training a new one\n", e.what());
    }
  } else {
    std::fprintf(stderr, "ildvs: no NODE model at %s: training one (ildvs train %s)\n", model.c_str(),
                 demos_file.c_str());
  }
  fs::create_directories(fs::path(model).parent_path());
  SupervisedProcess train("ildvs train",
                          {config::self_executable("ildvs"), "train", demos_file, "--out", model, "--quiet"},
                          log_path);
  const auto code = train.wait(10min);
  if (code != 0 || !fs::exists(model)) {
    return "training failed (exit " + std::to_string(code.value_or(-1)) + "); log " + log_path + ":\n" +
           log_tail(log_path);
  }
  return {};
}

}  // namespace ildvs::tools
