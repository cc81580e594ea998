// The sink that carries features to the controller (DDS), chosen by the `publish` config.
#pragma once

#include <memory>

#include "feature_sink.hpp"
#include "perception_config.hpp"

namespace ildvs::perception {

// nullptr for `kind: none`. Throws std::runtime_error when the transport cannot be set up.
std::unique_ptr<FeatureSink> make_publisher(const PublishConfig& config);

}  // namespace ildvs::perception
