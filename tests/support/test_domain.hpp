// The DDS domain of one test process (no DDS here: scripts and tests that only pass the number on use it).
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace ildvs::test {

// A DDS domain that no other test on this host uses, for as long as this process lives. Each of the domains
// 1..230 has a lock file; the first this process can flock (non-blocking) is its own, and the kernel drops
// the lock when the process ends, crash included. Parallel tests, parallel build trees and a second
// engineer's suite on the same host therefore never share one (1 + pid % 230 collided once in ~230 pairs).
// The search starts at pid % 230 so that concurrent tests rarely contend for the same file. Domain 0, a real
// system's default, is never used. Locks and returns another free domain each call (the lock is held until
// the process exits).
inline int acquire_test_domain() {
  const int start = static_cast<int>(getpid() % 230);
  for (int i = 0; i < 230; ++i) {
    const int d = 1 + (start + i) % 230;
    const std::string path = "/tmp/ildvs-test-dds-domain-" + std::to_string(d) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the lock lasts as long as we do
    ::close(fd);
  }
  throw std::runtime_error("all 230 test DDS domains are in use on this host");
}

// This process's domain: the first one it acquired.
inline int test_domain_id() {
  static const int domain = acquire_test_domain();
  return domain;
}

}  // namespace ildvs::test
