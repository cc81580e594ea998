// scripted_perception: a stand-in for ildvs-perception in the integration tests. It publishes real Features_
// samples over DDS at a camera rate, computed from a point scene (a square object) seen from the robot's pose
// as the controller reports it in Status_: a real closed loop through DDS, with the boxes a detector would
// give. It can stop publishing while staying alive (the hold test) and inject bad samples (the rejection
// test).
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>
#include <thread>
#include <vector>

#include "cli/args.hpp"
#include "controld_config.hpp"
#include "core/frames.hpp"
#include "dds/entity.hpp"
#include "dds/wire_pose.hpp"
#include "fault/scripted_features.hpp"
#include "rt/periodic_wakeup.hpp"

namespace {

using namespace ildvs;
namespace fault = ildvs::tools::fault;
using namespace std::chrono_literals;

std::vector<double> parse_list(const std::string& text, std::size_t count, const char* what) {
  std::vector<double> v;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ','))
    v.push_back(std::stod(item));
  if (v.size() != count)
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(count) +
                                " comma-separated numbers");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  std::string target_text = "0.5,0.0,0.1";
  double side = 0.10;
  double rate_hz = 30.0;
  double publish_for_s = 0.0;
  std::string inject;
  double inject_after_s = 1.0;
  int inject_count = 3;
  double wobble_m = 0.0;
  double wobble_period_s = 4.0;
  std::uint64_t first_seq = 1;
  std::string identity = "perception";
  cli::ArgParser args("scripted_perception",
                      "Scripted features publisher for the ildvs-controld integration tests.");
  args.option("--config", config_path, "the controller's config (camera, hand-eye, DDS settings)");
  args.option("--target", target_text,
              "centre of the square object in the robot base frame, x,y,z in metres");
  args.option("--side", side, "side of the square object in metres");
  args.option("--rate-hz", rate_hz, "camera rate");
  args.option("--publish-for-s", publish_for_s,
              "stop publishing after this long but stay alive (0: never stop)");
  args.choice("--inject", inject, {"", "nan", "out_of_range", "old", "future", "all"},
              "bad samples to send among the good ones");
  args.option("--inject-after-s", inject_after_s, "when to send them");
  args.option("--inject-count", inject_count, "how many of each kind");
  args.option("--wobble-m", wobble_m,
              "move the object sinusoidally along base x by this amplitude (a moving target)");
  args.option("--wobble-period-s", wobble_period_s, "period of that motion");
  args.option("--first-seq", first_seq, "the first sample's sequence number (a second writer's, say)");
  args.choice("--identity", identity, {"controld", "perception", "operator", "observer"},
              "DDS Security identity of the features writer (the security test tries the wrong ones)");
  if (auto code = args.parse(argc, argv)) return *code;

  try {
    const controld::ControldConfig cfg = controld::load_config(config_path);
    const auto t = parse_list(target_text, 3, "--target");
    const sim::PointScene object = sim::square_target(side);  // around the origin; placed at --target below
    sim::PointScene scene = object;
    const auto& camera = cfg.control.scheme.camera;

    // Features as perception, or the --identity under test. Reading the robot's pose from status, as a sim
    // camera does, needs a set-up made with `ildvs security init --simulation`.
    dds::Participant participant(cfg.dds, "scripted_perception", *dds::parse_role(identity));
    dds::Writer<msg::Features> writer(participant);
    dds::Reader<msg::Status> status(participant);
    if (!writer.wait_for_readers(1, 10s))
      throw std::runtime_error("no features reader (is ildvs-controld running?)");
    std::printf("publishing\n");
    std::fflush(stdout);

    std::vector<std::string> kinds;
    if (inject == "all") {
      kinds = {"nan", "out_of_range", "old", "future"};
    } else if (!inject.empty()) {
      kinds = {inject};
    }

    const auto start = std::chrono::steady_clock::now();
    const auto period_ns = static_cast<std::int64_t>(1e9 / rate_hz);
    std::int64_t next = ildvs::clock::monotonic_ns();
    bool have_pose = false;
    Pose measured;
    std::uint64_t seq = first_seq - 1;  // the first sample is numbered first_seq (wraps after 2⁶⁴−1)
    bool injected = false;
    msg::Status st{};
    for (;;) {
      while (status.take(st)) {
        measured = dds::pose_from_wire(st.pose_measured);
        have_pose = measured.orientation.norm() > 0.5;
      }
      next += period_ns;
      rt::sleep_until(next);
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (publish_for_s > 0.0 && elapsed > publish_for_s) continue;  // silent, but alive
      if (!have_pose) continue;
      const double wobble = wobble_m * std::sin(2.0 * 3.141592653589793 * elapsed / wobble_period_s);
      for (int i = 0; i < 4; ++i)
        scene.points_world[i] = object.points_world[i] + Eigen::Vector3d(t[0] + wobble, t[1], t[2]);

      msg::Features f =
          fault::observed_sample(scene, camera, compose(measured, cfg.control.scheme.ee_T_cam), "cup");
      f.class_id = 41;
      const auto publish = [&](msg::Features& s) {
        s.seq = ++seq;
        s.stamp_ns = ildvs::clock::realtime_ns();
        s.capture_mono_ns = ildvs::clock::monotonic_ns();
        writer.write(s);
      };
      if (!injected && !kinds.empty() && elapsed >= inject_after_s) {
        injected = true;
        for (const auto& kind : kinds) {
          for (int i = 0; i < inject_count; ++i) {
            msg::Features bad = f;
            bad.seq = ++seq;
            bad.stamp_ns = ildvs::clock::realtime_ns();
            bad.capture_mono_ns = ildvs::clock::monotonic_ns();
            bad.valid = true;
            if (kind == "nan") bad.filtered_corners[2] = std::numeric_limits<double>::quiet_NaN();
            if (kind == "out_of_range") {  // a detector box far outside the image, and its corners
              bad.raw_box[0] += 5000.0;
              bad.raw_box[2] += 5000.0;
              for (int k = 0; k < 8; k += 2)
                bad.filtered_corners[k] += 5000.0;
            }
            if (kind == "old") bad.capture_mono_ns -= 2'000'000'000;
            if (kind == "future") bad.capture_mono_ns += 2'000'000'000;
            writer.write(bad);
            std::this_thread::sleep_for(2ms);  // keep-last-1 best effort: give the reader each sample
            publish(f);                        // and a good one between them, so servoing stays fresh
            std::this_thread::sleep_for(2ms);
          }
        }
        std::printf("injected %zu\n", kinds.size() * static_cast<std::size_t>(inject_count));
        std::fflush(stdout);
        continue;
      }
      publish(f);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scripted_perception: %s\n", e.what());
    return 1;
  }
}
