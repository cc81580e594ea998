// The pictures tools write (demo.png, bars.png, ...) are written whole or not at all: a PNG a viewer or a
// report can open, of the figure's size, with no temporary left beside it, and a failure that names the path.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "plot/plot.hpp"
#include "support/temp_dir.hpp"

namespace ildvs::plot {
namespace {

namespace fs = std::filesystem;

Figure figure_of(int panels) {
  Figure f;
  f.title = "test";
  f.columns = 2;
  f.panel_width = 200;
  f.panel_height = 120;
  for (int i = 0; i < panels; ++i) {
    Panel p;
    p.title = "panel " + std::to_string(i);
    Series line;
    line.label = "line";
    line.x = {0.0, 1.0, 2.0};
    line.y = {0.0, 1.0, 4.0};
    p.series.push_back(line);
    f.panels.push_back(p);
  }
  return f;
}

std::size_t entries_in(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir))
    ++n;
  return n;
}

TEST(SavePng, WritesAPngOfTheFiguresSizeAndReplacesAPreviousOneWhole) {
  const test::TempDir dir("ildvs-plot");
  const fs::path png = dir.path() / "figure.png";
  save_png(figure_of(1), png.string());
  cv::Mat first = cv::imread(png.string());
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first.cols, 2 * 200);
  EXPECT_EQ(first.rows, 32 + 120);  // title band + one row of panels
  save_png(figure_of(3), png.string());
  cv::Mat second = cv::imread(png.string());
  ASSERT_FALSE(second.empty());
  EXPECT_EQ(second.rows, 32 + 2 * 120);
  EXPECT_EQ(entries_in(dir.path()), 1u) << "no temporary left beside the picture";
}

TEST(SavePng, AFailedWriteNamesThePathAndLeavesNothing) {
  const test::TempDir dir("ildvs-plot");
  const fs::path missing = dir.path() / "no-such-dir" / "figure.png";
  try {
    save_png(figure_of(1), missing.string());
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  // A directory where the picture should go: the rename fails, the directory stays, the temporary is removed.
  const fs::path taken = dir.path() / "taken.png";
  fs::create_directories(taken / "inside");
  EXPECT_THROW(save_png(figure_of(1), taken.string()), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(taken / "inside"));
  EXPECT_EQ(entries_in(dir.path()), 1u) << "only the directory that was there";
}

}  // namespace
}  // namespace ildvs::plot
