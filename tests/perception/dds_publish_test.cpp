// ildvs-perception publishing to a real DDS subscriber: the binary runs as a child process on loopback, on a
// domain of this test's own, and this test reads rt/ildvs/features with the project's DDS layer, as the
// controller does.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <future>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "dds/entity.hpp"
#include "dds/layout.hpp"
#include "feature_sink.hpp"
#include "support/dds_test_domain.hpp"
#include "test_files.hpp"
#include "wire/features_wire.hpp"

namespace ildvs::perception {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// The field-for-field mapping to the wire is tests/unit/features_wire_test.cpp's (shared/wire). What is
// perception's: a label too long for the wire never gets into a sample (so never onto the wire), and a
// detector whose class names cannot all be carried is refused before the first frame.
TEST(FeaturesWire, RejectsALabelTooLongForTheWire) {
  FeatureSample s;
  ASSERT_TRUE(s.class_label.assign("cup"));
  EXPECT_EQ(msg::text(wire::features_to_wire(s).class_label), "cup");
  EXPECT_FALSE(s.class_label.assign(std::string(64, 'x')));
  EXPECT_TRUE(s.class_label.empty());
  EXPECT_THROW(check_class_names({"cup", std::string(64, 'x')}), std::runtime_error);
  EXPECT_NO_THROW(check_class_names({"cup", std::string(63, 'x')}));
}

// The features log's line: the wire's JSON of the sample (exact), the tracker state after `valid`, the error
// last.
TEST(FeaturesLog, IsTheWireJsonWithTheTrackerStateAndTheError) {
  FrameReport r;
  r.features.seq = 3;
  r.features.valid = true;
  r.features.confidence = 0.1 + 0.2;
  r.features.filtered_corners[2] = 1.0 / 3.0;
  r.state = vision::TrackState::tracking;
  r.error = "camera: \"x\"\n";
  const nlohmann::ordered_json j = to_json(r);
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items())
    keys.push_back(key);
  ASSERT_EQ(keys.size(), dds::features_layout().fields.size() + 2);
  EXPECT_EQ(keys[6], "valid");
  EXPECT_EQ(keys[7], "state");
  EXPECT_EQ(keys.back(), "error");
  EXPECT_EQ(j["state"], "tracking");
  EXPECT_EQ(j["error"], "camera: \"x\"\n");
  EXPECT_EQ(j["confidence"].get<double>(), 0.1 + 0.2);
  nlohmann::ordered_json wire_only = nlohmann::ordered_json::parse(j.dump());
  wire_only.erase("state");
  wire_only.erase("error");
  const FeatureSample back = wire::features_from_json(wire_only);
  EXPECT_EQ(back.seq, 3u);
  EXPECT_EQ(back.confidence, 0.1 + 0.2);
  EXPECT_EQ(back.filtered_corners[2], 1.0 / 3.0);
}

// The features log appends (a restarted perception keeps the lines of the run before, which tell why it
// stopped) and, at its size limit, becomes FILE.1 with whole lines only, so a robot PC's disk never fills.
TEST(FeaturesLog, AppendsAcrossRestartsAndRotatesAtItsSizeWithWholeLines) {
  TempDir dir;
  const std::string path = (dir.path() / "features.jsonl").string();
  const auto lines_of = [](const std::string& p) {
    std::ifstream in(p);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);)
      lines.push_back(l);
    return lines;
  };
  FrameReport r;
  r.features.valid = true;
  const std::size_t line_bytes = to_json(r).dump().size() + 1;
  {
    auto sink = make_json_lines_sink(path, 100 * line_bytes);
    for (int i = 0; i < 3; ++i) {
      r.features.seq = static_cast<std::uint64_t>(i + 1);
      sink->publish(r);
    }
  }
  {
    auto restarted = make_json_lines_sink(path, 100 * line_bytes);
    r.features.seq = 4;
    restarted->publish(r);
  }
  EXPECT_EQ(lines_of(path).size(), 4u) << "the restart kept the first run's three lines";
  {
    // Room for 5 lines a file: the 4 there plus one, then a new file.
    auto sink = make_json_lines_sink(path, 5 * line_bytes);
    for (int i = 0; i < 3; ++i) {
      r.features.seq = static_cast<std::uint64_t>(5 + i);
      sink->publish(r);
    }
  }
  const auto older = lines_of(path + ".1");
  const auto newer = lines_of(path);
  ASSERT_EQ(older.size(), 5u);
  ASSERT_EQ(newer.size(), 2u);
  EXPECT_EQ(nlohmann::json::parse(older.back())["seq"], 5);
  EXPECT_EQ(nlohmann::json::parse(newer.front())["seq"], 6);
  for (const auto& l : older)
    EXPECT_TRUE(nlohmann::json::accept(l)) << "a torn line: " << l;
}

TEST(PerceptionOverDds, TheProcessPublishesFeaturesThatARealSubscriberReceives) {
  TempDir dir;
  const int domain = test::test_domain_id();
  std::ofstream(dir.path() / "dds.yaml")
      << "domain_id: " << domain
      << "\ncyclone_config: " << (repo_config_dir() / "cyclonedds-loopback.xml").string() << "\n";
  fs::create_directories(dir.path() / "frames");
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::rectangle(img, cv::Rect(100, 100, 60, 40), cv::Scalar(0, 0, 230), cv::FILLED);
  cv::imwrite((dir.path() / "frames" / "a.png").string(), img);
  std::ofstream(dir.path() / "p.yaml")
      << "camera_id: 3\n"
         "source: {kind: images, path: frames, loop: true, pace_fps: 30}\n"
         "detector: {kind: color, confidence: 0.5, color: {hue_min: 170, hue_max: 10, class_name: marker}}\n"
         "target: {class: marker}\n"
         "filter_window: 10\n"
         "publish: {kind: dds, dds_settings: dds.yaml}\n";

  dds::Participant participant(test::test_dds_settings(domain), "test-perception-subscriber",
                               dds::Role::controld);
  dds::Reader<msg::Features> reader(participant);
  dds::WaitSet ws(participant);
  ws.attach(reader.data_condition(), 1);

  const std::string cmd = std::string(ILDVS_PERCEPTION_BIN) + " --config " +
                          (dir.path() / "p.yaml").string() + " --frames 60 2>" +
                          (dir.path() / "stderr.txt").string();
  auto child = std::async(std::launch::async, [&] { return std::system(cmd.c_str()); });

  ASSERT_TRUE(reader.wait_for_writers(1, 10s)) << "ildvs-perception never matched";
  std::vector<msg::Features> got;
  std::vector<dds::SampleInfo> infos;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (got.size() < 20 && std::chrono::steady_clock::now() < deadline) {
    ws.wait(500ms);
    msg::Features f{};
    dds::SampleInfo info;
    while (reader.take(f, &info)) {
      got.push_back(f);
      infos.push_back(info);
    }
  }
  EXPECT_EQ(reader.liveliness().alive_writers, 1);
  const int status = child.get();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;

  ASSERT_GE(got.size(), 20u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    const msg::Features& f = got[i];
    if (i > 0) {
      EXPECT_GT(f.seq, got[i - 1].seq) << "sequence numbers increase";
    }
    EXPECT_TRUE(f.valid) << "seq " << f.seq;
    EXPECT_EQ(msg::text(f.class_label), "marker");
    EXPECT_EQ(f.camera_id, 3u);
    EXPECT_EQ(f.image_width, 320u);
    EXPECT_EQ(f.image_height, 240u);
    // 60 x 40 at (100, 100), squared: C1 (100, 90), C3 (160, 150).
    EXPECT_DOUBLE_EQ(f.filtered_corners[0], 100.0);
    EXPECT_DOUBLE_EQ(f.filtered_corners[1], 90.0);
    EXPECT_DOUBLE_EQ(f.filtered_corners[4], 160.0);
    EXPECT_DOUBLE_EQ(f.filtered_corners[5], 150.0);
    EXPECT_EQ(infos[i].source_stamp_ns, f.stamp_ns) << "the DDS source timestamp is the capture time";
  }
  EXPECT_EQ(got.back().frames_in_filter, 10u);

  // Once the process is gone, DDS itself tells the subscriber (liveliness lease, config/dds.yaml).
  ws.attach(reader.handle(), 2);
  const auto gone_by = std::chrono::steady_clock::now() + 5s;
  while (reader.liveliness().alive_writers > 0 && std::chrono::steady_clock::now() < gone_by)
    ws.wait(200ms);
  EXPECT_EQ(reader.liveliness().alive_writers, 0);
}

}  // namespace
}  // namespace ildvs::perception
