#include "support/child_process.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>

namespace ildvs::test {

ChildProcess::ChildProcess(std::vector<std::string> argv) : child_(std::move(argv), process::Output{}) {}

ChildProcess::~ChildProcess() = default;

bool ChildProcess::pump(std::chrono::milliseconds timeout) {
  pollfd fds[2] = {{child_.stdout_fd(), POLLIN, 0}, {child_.stderr_fd(), POLLIN, 0}};
  const int n = poll(fds, 2, static_cast<int>(timeout.count()));
  if (n <= 0) return false;
  bool got = false;
  char buf[4096];
  for (int i = 0; i < 2; ++i) {
    if (fds[i].revents & (POLLIN | POLLHUP)) {
      const ssize_t r = read(fds[i].fd, buf, sizeof buf);
      if (r > 0) {
        (i == 0 ? out_ : err_).append(buf, static_cast<std::size_t>(r));
        got = true;
      } else if (r == 0) {
        // End of this pipe: stop polling it.
        i == 0 ? child_.close_stdout() : child_.close_stderr();
        got = true;
      }
    }
  }
  return got;
}

std::optional<std::string> ChildProcess::read_line(std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (const auto nl = out_.find('\n'); nl != std::string::npos) {
      std::string line = out_.substr(0, nl);
      out_.erase(0, nl + 1);
      return line;
    }
    if (child_.stdout_fd() < 0) return std::nullopt;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    pump(left);
  }
}

std::optional<std::string> ChildProcess::wait_for_line(const std::string& fragment,
                                                       std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    auto line = read_line(left);
    if (!line) return std::nullopt;
    if (line->find(fragment) != std::string::npos) return line;
  }
}

bool ChildProcess::wait_for_stderr(const std::string& fragment, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (err_.find(fragment) == std::string::npos) {
    if (child_.stderr_fd() < 0) return false;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pump(left);
  }
  return true;
}

std::optional<int> ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto pipes_open = [&] { return child_.stdout_fd() >= 0 || child_.stderr_fd() >= 0; };
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (const auto code = child_.poll_exit()) {
      while (pipes_open()) {
        if (!pump(std::chrono::milliseconds(1000))) break;
      }
      return code;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    // Draining the pipes also keeps a chatty child from blocking on a full pipe; when both are closed, the
    // pidfd says when it exits.
    if (pipes_open()) {
      pump(std::min(left, std::chrono::milliseconds(20)));
    } else {
      child_.wait(left);
    }
  }
}

void ChildProcess::signal(int sig) {
  child_.signal(sig);
}

RunResult run(std::vector<std::string> argv, std::chrono::milliseconds timeout) {
  ChildProcess p(std::move(argv));
  RunResult r;
  const auto code = p.wait(timeout);
  r.exit_code = code ? *code : -1;
  r.out = p.remaining_stdout();
  r.err = p.stderr_text();
  return r;
}

}  // namespace ildvs::test
