// The DDS side of publishing: FeatureSample -> the wire type ildvs_msgs::msg::dds_::Features_ on
// rt/ildvs/features (topic, QoS and settings from shared/dds).
#pragma once

#include "dds/msgs.hpp"
#include "feature_sink.hpp"

namespace ildvs::perception {

// Field-for-field copy. Throws std::runtime_error when the class label does not fit the wire's bounded string
// (a truncated label would be silently wrong).
msg::Features to_wire(const FeatureSample& sample);

}  // namespace ildvs::perception
