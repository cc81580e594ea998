// Test helpers: a temporary directory removed at scope exit, and the locations of the sample photos and
// models.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/temp_dir.hpp"

namespace ildvs::perception {

// Each test's scratch directory (tests/support/temp_dir.hpp).
struct TempDir : test::TempDir {
  TempDir() : test::TempDir("ildvs-perception-test") {}
};

// Set by CMake: third_party_models (tools/fetch-models), opencv-doc's sample data, the repo's config/.
inline std::filesystem::path models_dir() {
  return ILDVS_TEST_MODELS_DIR;
}
inline std::filesystem::path sample_data_dir() {
  return ILDVS_TEST_SAMPLE_DATA_DIR;
}
inline std::filesystem::path repo_config_dir() {
  return ILDVS_TEST_CONFIG_DIR;
}
inline std::filesystem::path centernet_model() {
  return models_dir() / "centernet" / "centernet.pb";
}
// NanoDet-g converted at a square input of `size` (tools/fetch-models makes 416 and 320).
inline std::filesystem::path nanodet_model(int size) {
  return models_dir() / "nanodet" / ("nanodet-" + std::to_string(size) + ".pb");
}

// The CenterNet tests need tools/fetch-models and opencv-doc. On a developer machine without them they skip
// with the command to run; under CI (CI=true) a missing file is a failure, so CI cannot pass by skipping.
#define ILDVS_REQUIRE_FILE(path)                                                              \
  do {                                                                                        \
    if (!std::filesystem::exists(path)) {                                                     \
      const char* ci = std::getenv("CI");                                                     \
      if (ci && std::string(ci) == "true")                                                    \
        FAIL() << (path)                                                                      \
               << " is missing (run tools/fetch-models and "                                  \
                  "tools/install-deps)";                                                      \
      GTEST_SKIP() << (path) << " is missing: run tools/install-deps and tools/fetch-models"; \
    }                                                                                         \
  } while (0)

}  // namespace ildvs::perception
