// A child process started with posix_spawn and awaited through a pidfd with poll and a timeout (no sleeps).
// Its stdout and stderr go to pipes the owner reads, or are written to a log file (a long run never blocks on
// a full pipe; stdin is then /dev/null). The destructor kills (SIGKILL) and reaps a child still running.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace ildvs::process {

struct Output {
  // Empty: stdout and stderr on pipes (stdout_fd(), stderr_fd()). Else both written to this file (truncated).
  std::string log_path;
};

// The exit code of a waitpid status: the process's own, or 128 + the signal that killed it.
int exit_code_of(int wait_status);

class Child {
 public:
  // Throws std::runtime_error naming argv[0] (and the log file) when it cannot be started;
  // std::invalid_argument for an empty argv.
  Child(std::vector<std::string> argv, const Output& output);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // The exit code once it has exited; nullopt while running. Never blocks.
  std::optional<int> poll_exit();
  // Waits for the exit up to `timeout`; nullopt when it is still running then.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  // Sends `sig` unless it has already been reaped.
  void signal(int sig);
  // SIGTERM, wait up to `grace`, then SIGKILL. Returns the exit code; `killed` tells whether SIGKILL was
  // needed.
  int stop(std::chrono::milliseconds grace, bool& killed);

  // The read ends of the output pipes (-1 with a log file). The caller may close one and set it to -1 through
  // close_stdout()/close_stderr(); the rest are closed by the destructor.
  int stdout_fd() const { return out_fd_; }
  int stderr_fd() const { return err_fd_; }
  void close_stdout();
  void close_stderr();
  // Readable (poll) once the child has exited.
  int pidfd() const { return pidfd_; }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int pidfd_ = -1;
  int out_fd_ = -1;
  int err_fd_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace ildvs::process
