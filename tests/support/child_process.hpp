// A child process for integration tests: a process::Child (shared/process) with stdout and stderr on pipes,
// read line by line with a timeout (poll), never waited for with a sleep. The destructor kills a child that
// is still running.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "process/child.hpp"

namespace ildvs::test {

class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The next line of stdout (without '\n'), or nullopt on timeout or end of output.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout);
  // Lines until one contains `fragment`; that line, or nullopt on timeout.
  std::optional<std::string> wait_for_line(const std::string& fragment, std::chrono::milliseconds timeout);
  // Waits until stderr contains `fragment` (anywhere in what was written so far); false on timeout.
  bool wait_for_stderr(const std::string& fragment, std::chrono::milliseconds timeout);
  // Waits for the exit; returns the exit code (128 + signal when killed), or nullopt on timeout. Drains both
  // pipes.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  void signal(int sig);

  // Everything read from stdout that read_line has not returned yet, and all of stderr so far.
  const std::string& stderr_text() const { return err_; }
  std::string remaining_stdout() const { return out_; }
  pid_t pid() const { return child_.pid(); }

 private:
  bool pump(std::chrono::milliseconds timeout);  // reads what is available; false when nothing came in time

  process::Child child_;
  std::string out_;
  std::string err_;
};

// Runs a command to completion (timeout 60 s) and returns exit code, stdout and stderr.
struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
RunResult run(std::vector<std::string> argv, std::chrono::milliseconds timeout = std::chrono::seconds(60));

}  // namespace ildvs::test
