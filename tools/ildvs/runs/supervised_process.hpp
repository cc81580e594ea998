// A process `ildvs demo` starts, watches and stops: a process::Child (shared/process) with stdout and stderr
// written to a log file, named for the messages, stopped with SIGTERM first and SIGKILL only after a grace
// period.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "process/child.hpp"

namespace ildvs::tools {

class SupervisedProcess {
 public:
  // Throws std::runtime_error naming the program when it cannot be started or the log cannot be opened.
  SupervisedProcess(std::string name, std::vector<std::string> argv, const std::string& log_path);
  ~SupervisedProcess();  // a child still running is stopped (SIGTERM, SIGKILL after 5 s) and reaped
  SupervisedProcess(const SupervisedProcess&) = delete;
  SupervisedProcess& operator=(const SupervisedProcess&) = delete;

  // The exit code (128 + signal number when killed by a signal) once it has exited; nullopt while running.
  std::optional<int> poll_exit() { return child_.poll_exit(); }
  // Waits for the exit up to `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout) { return child_.wait(timeout); }
  // SIGTERM, wait up to `grace`, then SIGKILL. Returns the exit code; `killed` tells whether SIGKILL was
  // needed.
  int stop(std::chrono::milliseconds grace, bool& killed) { return child_.stop(grace, killed); }

  const std::string& name() const { return name_; }
  const std::string& log_path() const { return log_path_; }
  pid_t pid() const { return child_.pid(); }

 private:
  std::string name_;
  std::string log_path_;
  process::Child child_;
};

}  // namespace ildvs::tools
