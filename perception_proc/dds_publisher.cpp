// The DDS side of publishing: each frame's features sample, converted to the wire type once
// (wire/features_wire.hpp), on rt/ildvs/features (topic, QoS and settings from shared/dds).
#include "dds/error.hpp"
#include "dds_endpoint.hpp"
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

  std::string describe() const override { return describe_dds("DDS rt/ildvs/features", participant_, path_); }

 private:
  std::string path_;
  dds::Settings settings_;
  dds::Participant participant_;
  dds::Writer<msg::Features> writer_;
};

}  // namespace

std::unique_ptr<FeatureSink> make_publisher(const PublishConfig& config) {
  if (config.kind == PublishConfig::Kind::none) return nullptr;
  return make_dds_endpoint<DdsFeatureSink>("DDS publisher", config.dds_settings);
}

}  // namespace ildvs::perception
