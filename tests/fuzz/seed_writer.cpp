// Writes the binary seeds of the fuzz corpora (tests/fuzz/corpus/<target>/seed-*): inputs too structured to
// write by hand, made with the project's own encoders so they start the fuzzer deep inside each decoder. The
// text seeds (YAML, DBC, CSV) are copies of shipped files. Usage: fuzz_seed_writer CORPUS_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bus/canopen.hpp"
#include "bus/pose_protocol.hpp"
#include "bus/udp_transport.hpp"
#include "dds/msgs.hpp"
#include "dds/record_file.hpp"
#include "dds/topics.hpp"
#include "node/model.hpp"
#include "unit/node_test_model.hpp"

namespace fs = std::filesystem;
using namespace ildvs;

namespace {

void write(const fs::path& file, const void* bytes, std::size_t size) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary)
      .write(static_cast<const char*>(bytes), static_cast<std::streamsize>(size));
  std::printf("%s (%zu bytes)\n", file.c_str(), size);
}
void write(const fs::path& file, const std::string& s) {
  write(file, s.data(), s.size());
}

template <typename T>
void append(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

msg::Features features(std::uint64_t seq) {
  msg::Features f{};
  f.seq = seq;
  f.stamp_ns = 1'700'000'000'000'000'000;
  f.capture_mono_ns = 5'000'000'000;
  f.valid = true;
  f.image_width = 640;
  f.image_height = 480;
  f.frames_in_filter = 50;
  const double box[4] = {200, 170, 400, 330};
  const double square[8] = {200, 150, 200, 350, 400, 350, 400, 150};
  for (int i = 0; i < 4; ++i)
    f.raw_box[i] = box[i];
  for (int i = 0; i < 8; ++i)
    f.squared_corners[i] = f.filtered_corners[i] = square[i];
  (void)msg::set_text(f.class_label, "cup");
  return f;
}

void datagram(std::string& out, const bus::CanFrame& f) {
  std::uint8_t buf[bus::kUdpHeaderBytes + bus::kFdMaxLen];
  const std::size_t n = bus::encode_datagram(f, buf, sizeof buf);
  out.push_back(static_cast<char>(n));
  out.append(reinterpret_cast<const char*>(buf), n);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const fs::path dir = argv[1];

  const auto model = node::encode_model(node::testing::make_test_model(1, 8));
  write(dir / "model_file" / "seed-small-model", model.data(), model.size());

  const auto& features_topic = dds::topic_spec(dds::TopicId::features);
  std::string rec = dds::record_header_line({&features_topic}, 7) + "\n";
  for (std::uint64_t i = 1; i <= 2; ++i) {
    const msg::Features f = features(i);
    rec += dds::record_entry_line(static_cast<std::int64_t>(i) * 33'000'000, features_topic, 0, &f) + "\n";
  }
  write(dir / "recording" / "seed-two-features", rec);

  std::string wire;
  append(wire, std::int64_t{5'030'000'000});  // now
  append(wire, std::uint64_t{1});             // writer
  for (std::uint64_t i = 1; i <= 2; ++i)
    append(wire, features(i));
  write(dir / "features" / "seed-two-samples", wire);

  std::string cmd;
  append(cmd, std::int64_t{1'700'000'000'000'000'000});
  append(cmd, std::int64_t{1'700'000'000'100'000'000});
  cmd += std::string("set_desired") + '\0' + "box 220 140 420 340";
  write(dir / "command" / "seed-set-desired", cmd);

  // Pose-mode feedback (status and pose frames) and a CiA 402 heartbeat and TPDO, each as a datagram.
  std::string frames;
  Pose p;
  p.position = Eigen::Vector3d(0.4, 0.0, 0.4);
  p.orientation = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  bus::pose::PoseFrames pose_frames;
  for (std::uint8_t counter = 0; counter < 3; ++counter) {
    bus::pose::encode_pose(p, bus::pose::Direction::measured, false, counter, false, pose_frames);
    for (std::uint8_t i = 0; i < pose_frames.count; ++i)
      datagram(frames, pose_frames.frames[i]);
    datagram(frames, bus::pose::encode_status({}, counter));
  }
  datagram(frames, bus::canopen::encode_heartbeat(16, bus::canopen::NmtState::operational));
  bus::canopen::Tpdo1 tpdo{};
  datagram(frames, bus::canopen::encode_tpdo1(1, tpdo, true));
  write(dir / "bus_feedback" / "seed-pose-and-joint-frames", frames);
  return 0;
}
