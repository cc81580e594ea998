// Until the DDS layer (shared/dds) is on this branch, only `publish: {kind: none}` is available.
#include <stdexcept>

#include "publisher.hpp"

namespace ildvs::perception {

std::unique_ptr<FeatureSink> make_publisher(const PublishConfig& config) {
  if (config.kind == PublishConfig::Kind::none) return nullptr;
  throw std::runtime_error("publish.kind dds: this build has no DDS publisher yet");
}

}  // namespace ildvs::perception
