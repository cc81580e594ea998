#include "supervised_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace ildvs::tools {

SupervisedProcess::SupervisedProcess(std::string name, std::vector<std::string> argv,
                                     const std::string& log_path)
    : name_(std::move(name)), log_path_(log_path) {
  if (argv.empty()) throw std::invalid_argument(name_ + ": empty command");
  const int log = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error(log_path + ": cannot open log file: " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log, 1);
  posix_spawn_file_actions_adddup2(&actions, log, 2);
  std::vector<char*> args;
  for (auto& a : argv)
    args.push_back(a.data());
  args.push_back(nullptr);
  const int rc = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(log);
  if (rc != 0) throw std::runtime_error(name_ + ": cannot start " + argv[0] + ": " + std::strerror(rc));
  // glibc 2.36's <sys/pidfd.h> lacks extern "C" for C++: call the system call directly.
  pidfd_ = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));
  if (pidfd_ < 0) {
    const int e = errno;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    throw std::runtime_error(name_ + ": pidfd_open: " + std::strerror(e));
  }
}

SupervisedProcess::~SupervisedProcess() {
  bool killed = false;
  stop(std::chrono::seconds(5), killed);
  if (pidfd_ >= 0) close(pidfd_);
}

std::optional<int> SupervisedProcess::poll_exit() {
  if (exit_code_) return exit_code_;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_)
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return exit_code_;
}

std::optional<int> SupervisedProcess::wait(std::chrono::milliseconds timeout) {
  if (poll_exit()) return exit_code_;
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return poll_exit();
    pollfd fd{pidfd_, POLLIN, 0};
    ::poll(&fd, 1, static_cast<int>(left.count()));  // the pidfd turns readable when the child exits
    if (poll_exit()) return exit_code_;
  }
}

int SupervisedProcess::stop(std::chrono::milliseconds grace, bool& killed) {
  killed = false;
  if (poll_exit()) return *exit_code_;
  kill(pid_, SIGTERM);
  if (const auto code = wait(grace)) return *code;
  killed = true;
  kill(pid_, SIGKILL);
  return wait(std::chrono::seconds(10)).value_or(-1);
}

}  // namespace ildvs::tools
