#include "runs/supervised_process.hpp"

#include <stdexcept>

namespace ildvs::tools {
namespace {

// The child, or the spawner's error with the process's name in front.
process::Child start(const std::string& name, std::vector<std::string> argv, const std::string& log_path) {
  try {
    return process::Child(std::move(argv), {.log_path = log_path});
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(name + ": " + e.what());
  }
}

}  // namespace

SupervisedProcess::SupervisedProcess(std::string name, std::vector<std::string> argv,
                                     const std::string& log_path)
    : name_(std::move(name)), log_path_(log_path), child_(start(name_, std::move(argv), log_path)) {}

SupervisedProcess::~SupervisedProcess() {
  bool killed = false;
  stop(std::chrono::seconds(5), killed);
}

}  // namespace ildvs::tools
