// The training-curve plot: the trailing mean it overlays, the PNG it writes, dots and labels.
#include "engine/core/line_plot.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "test_util.h"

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

// Ticks at round values inside the axis, worked out by hand: the step is the smallest of 1, 2, 5
// times a power of ten giving at most 6 intervals over the span.
TEST(LinePlot, TicksAreRoundMultiplesInsideTheAxis) {
  auto expect_ticks = [](double lo, double hi, const std::vector<double>& want) {
    const std::vector<double> got = RoundTicks(lo, hi);
    ASSERT_EQ(got.size(), want.size()) << lo << ".." << hi;
    for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12 * (hi - lo)) << i;
  };
  // A cost axis padded below 0 (span 5.26, span / 6 = 0.88 -> step 1).
  expect_ticks(-0.239, 5.02, {0, 1, 2, 3, 4, 5});
  // Training steps 0..9e6 (1.5e6 -> step 2e6).
  expect_ticks(0, 9e6, {0, 2e6, 4e6, 6e6, 8e6});
  // eps' 0.3225..0.3775 (0.0092 -> step 0.01).
  expect_ticks(0.3225, 0.3775, {0.33, 0.34, 0.35, 0.36, 0.37});
  // A negative reward axis (span 3, 0.5 -> step 0.5), ends on ticks included.
  expect_ticks(-2, 1, {-2, -1.5, -1, -0.5, 0, 0.5, 1});
  // Exactly 0, never -0, so the label is "0".
  EXPECT_FALSE(std::signbit(RoundTicks(-1, 1)[2]));
}

TEST(LinePlot, WritesAPngOfTheAskedSize) {
  const std::string path = testing::TempPath("plot_test.png");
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

namespace semdp {
namespace {

// Dots without lines land where the documented plot area puts them, worked out by hand; no
// line joins them.
TEST(LinePlot, DotsLandAtTheirPointsAndNoLineJoinsThem) {
  const std::string path = testing::TempPath("plot_dots.png");
  PlotSeries s{"", {0, 1}, {0, 1}, {200, 0, 0}};
  s.line = false;
  s.dots = true;
  s.point_labels = {"a", "b"};
  WritePlotPng(path, {{"", "", {s}}}, 200, 150);
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 3);
  std::remove(path.c_str());
  ASSERT_NE(px, nullptr);
  ASSERT_EQ(w, 200);
  ASSERT_EQ(h, 150);
  auto red = [&](int x, int y) {
    const unsigned char* p = px + 3 * (static_cast<size_t>(y) * w + x);
    return p[0] == 200 && p[1] == 0 && p[2] == 0;
  };
  // The plot area: x 70 .. 180 px, y 30 .. 110 px. Both axes padded by 5% of the range 1 (a
  // scatter): x 70 .. 180 for -0.05 .. 1.05, so x = 0 at 70 + 0.05 / 1.1 * 110 = 75 and x = 1 at
  // 70 + 1.05 / 1.1 * 110 = 175; y 110 .. 30 for -0.05 .. 1.05, so y = 0 at
  // 110 - 0.05 / 1.1 * 80 = 106.4 and y = 1 at 110 - 1.05 / 1.1 * 80 = 33.6.
  EXPECT_TRUE(red(75, 106));
  EXPECT_TRUE(red(175, 34));
  EXPECT_FALSE(red(70, 106));  // 5 px left of the first point: outside its dot (radius 4)
  EXPECT_FALSE(red(125, 70));  // halfway: no line
  stbi_image_free(px);
}

// One point (a sweep of a single actor): it sits mid-axis on an axis 10% of its x wide, not on
// the left edge of an axis one unit wide. By hand: x 475000 .. 525000 over 70 .. 180 px puts
// 500000 at 125 px; y 1.5 .. 2.5 padded by 5% over 110 .. 30 px puts 2 at 70 px.
TEST(LinePlot, ASinglePointSitsMidAxis) {
  const std::string path = testing::TempPath("plot_one.png");
  PlotSeries s{"", {500000}, {2}, {200, 0, 0}};
  s.dots = true;
  WritePlotPng(path, {{"", "", {s}}}, 200, 150);
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 3);
  std::remove(path.c_str());
  ASSERT_NE(px, nullptr);
  auto red = [&](int x, int y) {
    const unsigned char* p = px + 3 * (static_cast<size_t>(y) * w + x);
    return p[0] == 200 && p[1] == 0 && p[2] == 0;
  };
  EXPECT_TRUE(red(125, 70));
  EXPECT_FALSE(red(71, 70));  // the left edge, where a one-unit axis put it
  stbi_image_free(px);
}

// A series is in the legend, right of the title, only with a label: by hand, with the title ""
// the first legend swatch is the line from x 110 to 130 px at y 14 px, above the plot area.
TEST(LinePlot, OnlyLabelledSeriesAreInTheLegend) {
  const std::string path = testing::TempPath("plot_legend.png");
  for (const std::string label : {"", "band"}) {
    PlotSeries s{label, {0, 1}, {0, 1}, {200, 0, 0}};
    WritePlotPng(path, {{"", "", {s}}}, 200, 150);
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 3);
    std::remove(path.c_str());
    ASSERT_NE(px, nullptr);
    const unsigned char* p = px + 3 * (static_cast<size_t>(14) * w + 120);
    EXPECT_EQ(p[0] == 200 && p[1] == 0 && p[2] == 0, !label.empty()) << label;
    stbi_image_free(px);
  }
}

}  // namespace
}  // namespace semdp
