#include "process/child.hpp"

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

namespace ildvs::process {
namespace {

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// The write end goes to the child; the read end stays here.
void open_pipe(int fds[2]) {
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
}

}  // namespace

int exit_code_of(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

Child::Child(std::vector<std::string> argv, const Output& output) {
  if (argv.empty()) throw std::invalid_argument("cannot start a process: empty command");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  int child_ends[2] = {-1, -1};
  if (output.log_path.empty()) {
    int out[2], err[2];
    open_pipe(out);
    try {
      open_pipe(err);
    } catch (...) {
      ::close(out[0]);
      ::close(out[1]);
      throw;
    }
    out_fd_ = out[0];
    err_fd_ = err[0];
    child_ends[0] = out[1];
    child_ends[1] = err[1];
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  } else {
    const int log = open(output.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log < 0) {
      posix_spawn_file_actions_destroy(&actions);
      throw std::runtime_error(output.log_path + ": cannot open log file: " + std::strerror(errno));
    }
    child_ends[0] = log;
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, log, 1);
    posix_spawn_file_actions_adddup2(&actions, log, 2);
  }
  std::vector<char*> args;
  for (auto& a : argv)
    args.push_back(a.data());
  args.push_back(nullptr);
  const int rc = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close_fd(child_ends[0]);
  close_fd(child_ends[1]);
  if (rc != 0) {
    close_fd(out_fd_);
    close_fd(err_fd_);
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  // glibc 2.36's <sys/pidfd.h> lacks extern "C" for C++: call the system call directly.
  pidfd_ = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));
  if (pidfd_ < 0) {
    const int e = errno;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    close_fd(out_fd_);
    close_fd(err_fd_);
    throw std::runtime_error(argv[0] + ": pidfd_open: " + std::strerror(e));
  }
}

Child::~Child() {
  if (!poll_exit()) {
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  close_fd(pidfd_);
  close_fd(out_fd_);
  close_fd(err_fd_);
}

std::optional<int> Child::poll_exit() {
  if (exit_code_) return exit_code_;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) exit_code_ = exit_code_of(status);
  return exit_code_;
}

std::optional<int> Child::wait(std::chrono::milliseconds timeout) {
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

void Child::signal(int sig) {
  if (!exit_code_) kill(pid_, sig);
}

int Child::stop(std::chrono::milliseconds grace, bool& killed) {
  killed = false;
  if (poll_exit()) return *exit_code_;
  kill(pid_, SIGTERM);
  if (const auto code = wait(grace)) return *code;
  killed = true;
  kill(pid_, SIGKILL);
  return wait(std::chrono::seconds(10)).value_or(-1);
}

void Child::close_stdout() {
  close_fd(out_fd_);
}
void Child::close_stderr() {
  close_fd(err_fd_);
}

}  // namespace ildvs::process
