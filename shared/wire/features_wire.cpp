#include "wire/features_wire.hpp"

#include <type_traits>

#include "dds/layout.hpp"
#include "dds/sample_json.hpp"

namespace ildvs::wire {
namespace {

// The wire's shapes, so a change of the IDL that the mapping below does not follow fails to compile.
static_assert(std::is_same_v<decltype(msg::Features::seq), decltype(FeatureSample::seq)>);
static_assert(std::is_same_v<decltype(msg::Features::stamp_ns), decltype(FeatureSample::stamp_ns)>);
static_assert(
    std::is_same_v<decltype(msg::Features::capture_mono_ns), decltype(FeatureSample::capture_mono_ns)>);
static_assert(std::is_same_v<decltype(msg::Features::camera_id), decltype(FeatureSample::camera_id)>);
static_assert(std::is_same_v<decltype(msg::Features::image_width), decltype(FeatureSample::image_width)>);
static_assert(std::is_same_v<decltype(msg::Features::image_height), decltype(FeatureSample::image_height)>);
static_assert(std::is_same_v<decltype(msg::Features::class_id), decltype(FeatureSample::class_id)>);
static_assert(std::is_same_v<decltype(msg::Features::confidence), decltype(FeatureSample::confidence)>);
static_assert(
    std::is_same_v<decltype(msg::Features::frames_in_filter), decltype(FeatureSample::frames_in_filter)>);
static_assert(std::is_same_v<decltype(msg::Features::filtered_capture_mono_ns),
                             decltype(FeatureSample::filtered_capture_mono_ns)>);
static_assert(sizeof(msg::Features::class_label) == ClassLabel::max_size + 1);
static_assert(std::extent_v<decltype(msg::Features::raw_box)> == 4);
static_assert(std::extent_v<decltype(msg::Features::squared_corners)> == CornerFeatures::RowsAtCompileTime);
static_assert(std::extent_v<decltype(msg::Features::filtered_corners)> == CornerFeatures::RowsAtCompileTime);

// The field mapping, once for both directions: `copy(sample_field, wire_field)` for every field that is the
// same type on both sides. S and M are FeatureSample and msg::Features, either of them const.
template <typename S, typename M, typename Copy>
void same_type_fields(S& s, M& m, Copy copy) {
  copy(s.seq, m.seq);
  copy(s.stamp_ns, m.stamp_ns);
  copy(s.capture_mono_ns, m.capture_mono_ns);
  copy(s.camera_id, m.camera_id);
  copy(s.image_width, m.image_width);
  copy(s.image_height, m.image_height);
  copy(s.valid, m.valid);
  copy(s.class_id, m.class_id);
  copy(s.confidence, m.confidence);
  copy(s.raw_box.u_min, m.raw_box[0]);
  copy(s.raw_box.v_min, m.raw_box[1]);
  copy(s.raw_box.u_max, m.raw_box[2]);
  copy(s.raw_box.v_max, m.raw_box[3]);
  for (int i = 0; i < 8; ++i) {
    copy(s.squared_corners[i], m.squared_corners[i]);
    copy(s.filtered_corners[i], m.filtered_corners[i]);
  }
  copy(s.frames_in_filter, m.frames_in_filter);
  copy(s.filtered_capture_mono_ns, m.filtered_capture_mono_ns);
  copy(s.tracked, m.tracked);
}

}  // namespace

msg::Features features_to_wire(const FeatureSample& s) {
  msg::Features m{};
  same_type_fields(s, m, [](const auto& from, auto& to) { to = from; });
  // ClassLabel holds at most the wire's bound and no NUL, so this always fits.
  (void)msg::set_text(m.class_label, s.class_label.view());
  return m;
}

FeatureSample features_from_wire(const msg::Features& m, std::int64_t received_mono_ns) {
  FeatureSample s;
  same_type_fields(s, m, [](auto& to, const auto& from) { to = from; });
  // Only a label that fills the whole buffer without a terminating NUL (a faulty writer) does not fit: it
  // arrives empty rather than cut.
  (void)s.class_label.assign(msg::text(m.class_label));
  s.received_mono_ns = received_mono_ns;
  return s;
}

nlohmann::ordered_json features_to_json(const FeatureSample& sample) {
  const msg::Features m = features_to_wire(sample);
  return dds::sample_to_json(dds::features_layout(), &m);
}

FeatureSample features_from_json(const nlohmann::ordered_json& json) {
  msg::Features m{};
  dds::sample_from_json(dds::features_layout(), json, &m, "features");
  return features_from_wire(m);
}

}  // namespace ildvs::wire
