// DDS settings for tests: the repository's loopback configuration on a domain of the test's own, so tests
// running in parallel (ctest -j, other engineers' suites on the same host) never see each other's samples.
#pragma once

#include <unistd.h>

#include <string>

#include "dds/settings.hpp"

namespace ildvs::test {

// 1..230 from the process id; domain 0 (the default of a real system) is never used by tests.
inline int test_domain_id() {
  return 1 + static_cast<int>(getpid() % 230);
}

inline dds::Settings test_dds_settings(int domain_id = test_domain_id()) {
  dds::Settings s = dds::load_settings(std::string(ILDVS_TEST_CONFIG_DIR) + "/dds.yaml");
  s.domain_id = domain_id;
  return s;
}

}  // namespace ildvs::test
