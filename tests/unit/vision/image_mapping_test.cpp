#include "vision/image_mapping.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "support/box_near.hpp"

namespace ildvs::vision {
namespace {

TEST(ImageMapping, LetterboxOf640x480Into640x640PadsTopAndBottomBy80) {
  const ImageMapping m = letterbox(640, 480, 640, 640);
  EXPECT_DOUBLE_EQ(m.scale_x, 1.0);
  EXPECT_DOUBLE_EQ(m.scale_y, 1.0);
  EXPECT_DOUBLE_EQ(m.pad_x, 0.0);
  EXPECT_DOUBLE_EQ(m.pad_y, 80.0);
  EXPECT_EQ(m.scaled_height(), 480);
}

TEST(ImageMapping, LetterboxOfPortraitImagePadsLeftAndRight) {
  const ImageMapping m = letterbox(300, 600, 416, 416);  // scale 416/600, scaled width 208
  EXPECT_NEAR(m.scale_x, 416.0 / 600.0, 1e-12);
  EXPECT_EQ(m.scaled_width(), 208);
  EXPECT_DOUBLE_EQ(m.pad_x, 104.0);
  EXPECT_DOUBLE_EQ(m.pad_y, 0.0);
}

TEST(ImageMapping, LetterboxRoundTripRecoversSourceBox) {
  const ImageMapping m = letterbox(1280, 720, 640, 640);
  const Box src{100.0, 50.0, 400.0, 300.0};
  const Box back = to_source(m, to_net(m, src));
  EXPECT_TRUE(test::box_near(back, {100.0, 50.0, 400.0, 300.0}, 1e-9));
  // Net (320, 320) is the centre of the padded input and maps to the source centre.
  const Box centre = to_source(m, {320.0, 320.0, 321.0, 321.0});
  EXPECT_NEAR(centre.u_min, 640.0, 1e-9);
  EXPECT_NEAR(centre.v_min, 360.0, 1e-9);
}

TEST(ImageMapping, StretchScalesAxesIndependently) {
  const ImageMapping m = stretch(640, 480, 512, 512);
  const Box b = to_source(m, {256.0, 256.0, 512.0, 512.0});
  EXPECT_TRUE(test::box_near(b, {320.0, 240.0, 640.0, 480.0}, 1e-9));
}

TEST(ImageMapping, BoxesReachingIntoThePaddingAreClippedToTheImage) {
  const ImageMapping m = letterbox(640, 480, 640, 640);
  const Box b = to_source(m, {-20.0, 10.0, 700.0, 630.0});  // left of the image, into both pad bands
  EXPECT_DOUBLE_EQ(b.u_min, 0.0);
  EXPECT_DOUBLE_EQ(b.v_min, 0.0);
  EXPECT_DOUBLE_EQ(b.u_max, 640.0);
  EXPECT_DOUBLE_EQ(b.v_max, 480.0);
}

TEST(ImageMapping, RejectsNonPositiveSizes) {
  EXPECT_THROW(letterbox(0, 480, 640, 640), std::invalid_argument);
  EXPECT_THROW(stretch(640, 480, 640, -1), std::invalid_argument);
}

}  // namespace
}  // namespace ildvs::vision
