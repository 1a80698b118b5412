// The training-curve plot: the trailing mean it overlays and the PNG it writes.
#include "engine/core/line_plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "engine/core/error.h"
#include "engine/core/files.h"

namespace semdp {
namespace {

TEST(LinePlot, TrailingMeanAveragesTheLastWindowPoints) {
  PlotSeries s;
  s.x = {10, 20, 30, 40, 50};
  s.y = {1, 3, 5, 7, 100};
  const PlotSeries m = TrailingMean(s, 3, "mean", {1, 2, 3});
  EXPECT_EQ(m.label, "mean");
  EXPECT_EQ(m.rgb[2], 3);
  EXPECT_EQ(m.x, s.x);
  // By hand: 1, (1+3)/2, (1+3+5)/3, (3+5+7)/3, (5+7+100)/3.
  const std::vector<double> expect = {1, 2, 3, 5, 112.0 / 3};
  ASSERT_EQ(m.y.size(), expect.size());
  for (size_t i = 0; i < expect.size(); ++i) EXPECT_NEAR(m.y[i], expect[i], 1e-12) << i;
  EXPECT_EQ(TrailingMean(s, 1, "", {0, 0, 0}).y, s.y);
  EXPECT_THROW(TrailingMean(s, 0, "", {0, 0, 0}), Error);
}

TEST(LinePlot, WritesAPngOfTheAskedSize) {
  const std::string path = "/tmp/semdp_plot_test_" + std::to_string(::getpid()) + ".png";
  PlotSeries s{"train", {0, 1, 2}, {0, 1, 4}};
  WritePlotPng(path, {{"reward", "steps", {s}}, {"cost", "steps", {s}}}, 400, 150);
  const std::string png = ReadFile(path);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // IHDR: big-endian width and height at bytes 16 and 20; panels stack vertically.
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 400);
  EXPECT_EQ(be32(20), 300);
  std::remove(path.c_str());
  EXPECT_THROW(WritePlotPng(path, {}), Error);
}

}  // namespace
}  // namespace semdp
