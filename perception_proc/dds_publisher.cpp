// The DDS side of publishing: each frame's features sample, converted to the wire type once
// (wire/features_wire.hpp), on rt/ildvs/features (topic, QoS and settings from shared/dds).
#include <stdexcept>

#include "dds/entity.hpp"
#include "dds/error.hpp"
#include "dds/settings.hpp"
#include "publisher.hpp"
#include "wire/features_wire.hpp"

namespace ildvs::perception {
namespace {

class DdsFeatureSink final : public FeatureSink {
 public:
  explicit DdsFeatureSink(const std::string& settings_path)
      : path_(settings_path),
        settings_(dds::load_settings(settings_path)),
        participant_(settings_, "ildvs-perception", dds::Role::perception),
        writer_(participant_) {}

  void publish(const FrameReport& r) override {
    const msg::Features on_wire = wire::features_to_wire(r.features);
    // The DDS source timestamp is the capture time, not the write time, so a reader's age check measures the
    // whole pipeline (the layer's write() would stamp "now").
    dds::check(dds_write_ts(writer_.handle(), &on_wire, r.features.stamp_ns), "dds_write_ts",
               "rt/ildvs/features");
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
