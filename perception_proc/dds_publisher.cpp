#include "dds_publisher.hpp"

#include <stdexcept>

#include "dds/entity.hpp"
#include "dds/error.hpp"
#include "dds/settings.hpp"
#include "publisher.hpp"

namespace ildvs::perception {
namespace {

class DdsFeatureSink final : public FeatureSink {
 public:
  explicit DdsFeatureSink(const std::string& settings_path)
      : path_(settings_path),
        settings_(dds::load_settings(settings_path)),
        participant_(settings_, "ildvs-perception", dds::Role::perception),
        writer_(participant_) {}

  void publish(const FeatureSample& s) override {
    const msg::Features wire = to_wire(s);
    // The DDS source timestamp is the capture time, not the write time, so a reader's age check measures the
    // whole pipeline (the layer's write() would stamp "now").
    dds::check(dds_write_ts(writer_.handle(), &wire, s.stamp_ns), "dds_write_ts", "rt/ildvs/features");
  }

  std::string describe() const override {
    return "DDS rt/ildvs/features (domain " + std::to_string(participant_.domain_id()) + ", settings " +
           path_ + ")";
  }

 private:
  std::string path_;
  dds::Settings settings_;
  dds::Participant participant_;
  dds::Writer<msg::Features> writer_;
};

}  // namespace

msg::Features to_wire(const FeatureSample& s) {
  msg::Features m{};
  m.seq = s.seq;
  m.stamp_ns = s.stamp_ns;
  m.capture_mono_ns = s.capture_mono_ns;
  m.camera_id = s.camera_id;
  m.image_width = s.image_width;
  m.image_height = s.image_height;
  m.valid = s.valid;
  if (!msg::set_text(m.class_label, s.class_label)) {
    throw std::runtime_error("class label '" + s.class_label + "' does not fit the Features wire type (" +
                             std::to_string(sizeof m.class_label - 1) + " characters)");
  }
  m.class_id = s.class_id;
  m.confidence = s.confidence;
  for (std::size_t i = 0; i < 4; ++i)
    m.raw_box[i] = s.raw_box[i];
  for (std::size_t i = 0; i < 8; ++i) {
    m.squared_corners[i] = s.squared_corners[i];
    m.filtered_corners[i] = s.filtered_corners[i];
  }
  m.frames_in_filter = s.frames_in_filter;
  m.filtered_capture_mono_ns = s.filtered_capture_mono_ns;
  m.tracked = s.tracked;
  return m;
}

std::unique_ptr<FeatureSink> make_publisher(const PublishConfig& config) {
  if (config.kind == PublishConfig::Kind::none) return nullptr;
  const std::string path = config.dds_settings.empty() ? dds::default_settings_path() : config.dds_settings;
  try {
    return std::make_unique<DdsFeatureSink>(path);
  } catch (const config::ConfigError&) {
    throw;  // already names the file, line and key
  } catch (const std::exception& e) {
    throw std::runtime_error("DDS publisher (settings " + path + "): " + e.what());
  }
}

}  // namespace ildvs::perception
