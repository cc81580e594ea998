// DDS settings for tests: the repository's loopback configuration on a domain of the test's own, so tests
// running in parallel (ctest -j, other engineers' suites on the same host) never see each other's samples.
#pragma once

#include <string>

#include "dds/settings.hpp"
#include "support/test_domain.hpp"

namespace ildvs::test {

inline dds::Settings test_dds_settings(int domain_id = test_domain_id()) {
  dds::Settings s = dds::load_settings(std::string(ILDVS_TEST_CONFIG_DIR) + "/dds.yaml");
  s.domain_id = domain_id;
  return s;
}

}  // namespace ildvs::test
