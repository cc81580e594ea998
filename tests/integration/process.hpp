// Child processes for the integration tests: spawned with posix_spawn, stdout and stderr captured to files,
// waited for with a timeout, signalled by pid. The destructor kills what is still running, so a failed test
// never leaves a daemon behind.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace ildvs::test {

class Process {
 public:
  Process(const std::vector<std::string>& argv, const std::string& output_prefix,
          const std::vector<std::string>& extra_env = {})
      : stdout_path_(output_prefix + ".stdout"), stderr_path_(output_prefix + ".stderr") {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, stdout_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, stderr_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> args;
    for (const auto& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::vector<std::string> env_storage;
    for (char** e = environ; *e; ++e)
      env_storage.emplace_back(*e);
    for (const auto& e : extra_env)
      env_storage.push_back(e);
    std::vector<char*> env;
    for (auto& e : env_storage)
      env.push_back(e.data());
    env.push_back(nullptr);
    const int err = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), env.data());
    posix_spawn_file_actions_destroy(&actions);
    if (err != 0) throw std::runtime_error("posix_spawn " + argv[0] + " failed: " + std::to_string(err));
  }
  ~Process() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      wait_for_exit(std::chrono::seconds(5));
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  bool running() {
    if (exit_status_) return false;
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) exit_status_ = status;
    return !exit_status_;
  }
  void signal(int sig) { ::kill(pid_, sig); }

  // The exit code (or 128 + signal), or nullopt if it did not exit within the timeout.
  std::optional<int> wait_for_exit(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (running() && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!exit_status_) return std::nullopt;
    if (WIFEXITED(*exit_status_)) return WEXITSTATUS(*exit_status_);
    return 128 + WTERMSIG(*exit_status_);
  }

  std::string stdout_text() const { return read(stdout_path_); }
  std::string stderr_text() const { return read(stderr_path_); }
  // Waits until stdout contains `text` (the child prints a marker when it is ready).
  bool wait_for_stdout(const std::string& text, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (stdout_text().find(text) != std::string::npos) return true;
      if (!running()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

 private:
  static std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  pid_t pid_ = -1;
  std::optional<int> exit_status_;
  std::string stdout_path_;
  std::string stderr_path_;
};

}  // namespace ildvs::test
