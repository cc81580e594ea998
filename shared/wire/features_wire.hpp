// The features sample on the wire: the one conversion between the core's FeatureSample and the wire type
// msg::Features (field for field, tests/unit/features_wire_test.cpp), and its one JSON form (perception's
// features log, `ildvs topic echo`, record and replay): the wire type's, lossless (dds/sample_json.hpp).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "core/feature_sample.hpp"
#include "dds/msgs.hpp"

namespace ildvs::wire {

msg::Features features_to_wire(const FeatureSample& sample);
// `received_mono_ns`: when the consumer took the sample (FeatureSample::received_mono_ns).
FeatureSample features_from_wire(const msg::Features& wire, std::int64_t received_mono_ns = 0);

// One key per wire field in IDL order; doubles in their shortest exact form, non-finite ones as "nan", "inf",
// "-inf".
nlohmann::ordered_json features_to_json(const FeatureSample& sample);
// Strict: a missing or unknown key, a wrong type or a value out of range is a dds::SampleError naming the
// field ("features.raw_box[2]: expects a number ...").
FeatureSample features_from_json(const nlohmann::ordered_json& json);

}  // namespace ildvs::wire
