// shared/process: the one spawner of the tools and the tests: exit codes, a signal's 128 + n, a wait that
// times out, SIGTERM refused so SIGKILL follows, output to pipes and to a log file, a program that is
// missing.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "process/child.hpp"

namespace ildvs::process {
namespace {

using namespace std::chrono_literals;

std::string read_all(int fd) {
  std::string text;
  char buf[256];
  for (ssize_t r; (r = read(fd, buf, sizeof buf)) > 0;)
    text.append(buf, static_cast<std::size_t>(r));
  return text;
}

TEST(Child, ReturnsTheExitCode) {
  Child c({"/bin/sh", "-c", "exit 3"}, {});
  EXPECT_EQ(c.wait(10s), 3);
  EXPECT_EQ(c.poll_exit(), 3);  // reaped once, remembered
}

TEST(Child, KilledBySignalIs128PlusTheSignal) {
  Child c({"/bin/sleep", "30"}, {});
  EXPECT_EQ(c.poll_exit(), std::nullopt);
  c.signal(SIGTERM);
  EXPECT_EQ(c.wait(10s), 128 + SIGTERM);
}

TEST(Child, AWaitTimesOutWhileItRuns) {
  Child c({"/bin/sleep", "30"}, {});
  EXPECT_EQ(c.wait(50ms), std::nullopt);
  bool killed = true;
  EXPECT_EQ(c.stop(10s, killed), 128 + SIGTERM);
  EXPECT_FALSE(killed);
}

TEST(Child, StopKillsAChildThatIgnoresSigterm) {
  // An ignored signal stays ignored across exec: sleep itself ignores SIGTERM.
  Child c({"/bin/sh", "-c", "trap '' TERM; echo ready; exec /bin/sleep 30"}, {});
  char buf[6] = {};
  ASSERT_EQ(read(c.stdout_fd(), buf, sizeof buf), 6);  // the trap is set: SIGTERM cannot end it now
  bool killed = false;
  EXPECT_EQ(c.stop(200ms, killed), 128 + SIGKILL);
  EXPECT_TRUE(killed);
}

TEST(Child, OutputOnPipes) {
  Child c({"/bin/sh", "-c", "echo out; echo err >&2"}, {});
  EXPECT_EQ(c.wait(10s), 0);
  EXPECT_EQ(read_all(c.stdout_fd()), "out\n");
  EXPECT_EQ(read_all(c.stderr_fd()), "err\n");
}

TEST(Child, OutputToALogFileAndNoInput) {
  const auto log =
      std::filesystem::temp_directory_path() / ("ildvs-child-" + std::to_string(getpid()) + ".log");
  {
    Child c({"/bin/sh", "-c", "echo out; echo err >&2; cat"}, {.log_path = log.string()});
    EXPECT_EQ(c.stdout_fd(), -1);
    EXPECT_EQ(c.wait(10s), 0);  // cat reads /dev/null: ends at once
  }
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(log);
  EXPECT_EQ(text.str(), "out\nerr\n");
}

TEST(Child, AMissingProgramThrowsNamingIt) {
  try {
    Child c({"/nonexistent/ildvs-no-such-program"}, {});
    FAIL() << "started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start /nonexistent/ildvs-no-such-program"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Child({}, {}), std::invalid_argument);
  EXPECT_THROW(Child({"/bin/true"}, {.log_path = "/nonexistent/dir/x.log"}), std::runtime_error);
}

}  // namespace
}  // namespace ildvs::process
