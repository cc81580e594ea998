// The box hand-off between the detector and the frame-to-frame tracker: the pure rules (vision/box_handoff)
// and the optical-flow box tracker on synthetic moving images with a known truth and on a real video
// (opencv-doc's vtest.avi), where the truth is the start: a box followed forward and back again must return.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "flow_box_tracker.hpp"
#include "test_files.hpp"
#include "vision/box_handoff.hpp"

namespace ildvs::perception {
namespace {

TEST(BoxHandoff, AgreeingBoxesReAnchorAndADisagreeingOneIsDropped) {
  const vision::HandoffParams p{0.5, 10};
  const Box detected{100, 100, 200, 200};
  EXPECT_EQ(vision::judge(std::nullopt, detected, p), vision::HandoffVerdict::anchor);
  // Shifted by 10 px: IoU 90*100 / (2*10000 - 9000) = 0.818.
  EXPECT_EQ(vision::judge(Box{110, 100, 210, 200}, detected, p), vision::HandoffVerdict::agree);
  // Shifted by 40 px: IoU 6000 / 14000 = 0.43, below 0.5.
  EXPECT_EQ(vision::judge(Box{140, 100, 240, 200}, detected, p), vision::HandoffVerdict::disagree);
  EXPECT_DOUBLE_EQ(vision::centre_drift_px(Box{103, 96, 203, 196}, detected), 5.0);
}

TEST(BoxHandoff, ABoxCoastsAtMostMaxCoastFrames) {
  const vision::HandoffParams p{0.3, 3};
  EXPECT_TRUE(vision::may_coast(0, p));
  EXPECT_TRUE(vision::may_coast(3, p));
  EXPECT_FALSE(vision::may_coast(4, p));
}

// A 640 x 480 grey frame with low noise and a textured 80 x 60 patch (a checkerboard of 10 px squares) whose
// top-left corner is at (x, y).
cv::Mat textured_patch_frame(double x, double y, cv::RNG& rng) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(100));
  cv::Mat noise(img.size(), CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 6);
  img += noise;
  cv::Mat patch(60, 80, CV_8UC1);
  for (int r = 0; r < patch.rows; ++r)
    for (int c = 0; c < patch.cols; ++c)
      patch.at<unsigned char>(r, c) = ((r / 10 + c / 10) % 2) ? 220 : 30;
  // Sub-pixel placement by an affine warp, so the motion is not a whole number of pixels.
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, x, 0, 1, y);
  cv::Mat placed(img.size(), CV_8UC1, cv::Scalar(0)), mask(img.size(), CV_8UC1, cv::Scalar(0));
  cv::warpAffine(patch, placed, shift, img.size());
  cv::warpAffine(cv::Mat(patch.size(), CV_8UC1, cv::Scalar(255)), mask, shift, img.size());
  placed.copyTo(img, mask > 128);
  return img;
}

TEST(FlowBoxTracker, FollowsAMovingTexturedPatchWithinAPixel) {
  cv::RNG rng(7);
  FlowBoxTracker tracker({64, 6});
  const double vx = 3.4, vy = -1.3;
  ASSERT_TRUE(tracker.anchor(textured_patch_frame(200, 200, rng), Box{200, 200, 280, 260}));
  for (int k = 1; k <= 20; ++k) {
    const double x = 200 + vx * k, y = 200 + vy * k;
    const auto box = tracker.advance(textured_patch_frame(x, y, rng));
    ASSERT_TRUE(box) << "lost at frame " << k;
    EXPECT_NEAR(box->u_min, x, 1.0) << k;
    EXPECT_NEAR(box->v_min, y, 1.0) << k;
    EXPECT_NEAR(box->width(), 80.0, 1.5) << k;
    EXPECT_NEAR(box->height(), 60.0, 1.5) << k;
  }
}

TEST(FlowBoxTracker, LosesThePatchWhenItVanishesAndRefusesATexturelessBox) {
  cv::RNG rng(3);
  FlowBoxTracker tracker({64, 6});
  ASSERT_TRUE(tracker.anchor(textured_patch_frame(100, 100, rng), Box{100, 100, 180, 160}));
  ASSERT_TRUE(tracker.advance(textured_patch_frame(102, 100, rng)));
  const cv::Mat flat(480, 640, CV_8UC1, cv::Scalar(100));
  // The patch is gone: its corners do not survive (or scatter), so the box is dropped, not carried on.
  EXPECT_FALSE(tracker.advance(flat));
  EXPECT_FALSE(tracker.active());
  EXPECT_FALSE(tracker.anchor(flat, Box{100, 100, 180, 160}));
}

TEST(FlowBoxTracker, OnTheVtestVideoABoxFollowedForwardAndBackReturnsToItsStart) {
  ILDVS_REQUIRE_FILE(sample_data_dir() / "vtest.avi");
  cv::VideoCapture video((sample_data_dir() / "vtest.avi").string());
  ASSERT_TRUE(video.isOpened());
  std::vector<cv::Mat> frames;
  for (cv::Mat bgr; frames.size() < 16 && video.read(bgr);) {
    cv::Mat gray;
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
    frames.push_back(gray);
  }
  ASSERT_EQ(frames.size(), 16u);
  // The middle of the 768 x 576 street scene: pedestrians over paving, textured throughout.
  const Box start{300, 200, 460, 400};
  FlowBoxTracker tracker({64, 6});
  ASSERT_TRUE(tracker.anchor(frames.front(), start));
  for (std::size_t k = 1; k < frames.size(); ++k)
    ASSERT_TRUE(tracker.advance(frames[k])) << "forward, frame " << k;
  const Box far = *tracker.box();
  ASSERT_TRUE(tracker.anchor(frames.back(), far));
  for (std::size_t k = frames.size() - 1; k-- > 0;)
    ASSERT_TRUE(tracker.advance(frames[k])) << "back, frame " << k;
  EXPECT_LT(vision::centre_drift_px(*tracker.box(), start), 3.0);
  EXPECT_NEAR(tracker.box()->width(), start.width(), 0.05 * start.width());
}

}  // namespace
}  // namespace ildvs::perception
