#include "pose_feed.hpp"

#include "dds/msgs.hpp"
#include "dds/wire_pose.hpp"
#include "dds_endpoint.hpp"

namespace ildvs::perception {
namespace {

class StatusPoseFeed final : public PoseFeed {
 public:
  explicit StatusPoseFeed(const std::string& path)
      : path_(path),
        participant_(dds::load_settings(path), "ildvs-perception-sim", dds::Role::perception),
        status_(participant_) {}

  std::optional<TimedPose> latest() override {
    msg::Status s{};
    dds::SampleInfo info;
    while (status_.take(s, &info)) {
      const auto [p, q] = dds::pose_from_wire(s.pose_measured);
      // A controller without robot feedback yet reports a zero pose: not a place to render from.
      if (!p.allFinite() || !q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3) continue;
      latest_ = TimedPose{{p, q.normalized()}, info.source_stamp_ns};
    }
    return latest_;
  }

  std::string describe() const override {
    return describe_dds("pose from rt/ildvs/status", participant_, path_);
  }

 private:
  std::string path_;
  dds::Participant participant_;
  dds::Reader<msg::Status> status_;
  std::optional<TimedPose> latest_;
};

class FixedPoseFeed final : public PoseFeed {
 public:
  explicit FixedPoseFeed(const Pose& p) : pose_(p) {}
  std::optional<TimedPose> latest() override { return TimedPose{pose_, ildvs::clock::realtime_ns()}; }
  std::string describe() const override { return "fixed pose"; }

 private:
  Pose pose_;
};

}  // namespace

std::unique_ptr<PoseFeed> make_status_pose_feed(const std::string& dds_settings_path) {
  return make_dds_endpoint<StatusPoseFeed>("sim source: status reader", dds_settings_path);
}

std::unique_ptr<PoseFeed> make_fixed_pose_feed(const Pose& base_T_ee) {
  return std::make_unique<FixedPoseFeed>(base_T_ee);
}

}  // namespace ildvs::perception
