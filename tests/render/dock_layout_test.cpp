// Pure geometry, no GL: here only because the unit-test binary links no panel code.
// The docked layout's geometry, against sizes worked out by hand from its rules: columns of
// 290 and 330 px and a 175 px strip at 720 px high, scaled with the window's height (and
// width, past 16:9); each column at most a third of the window; the view gets the rest.
#include <gtest/gtest.h>

#include "ui/panels/dock_layout.h"

namespace semdp::ui {
namespace {

void ExpectRect(const PixelRect& r, float x, float y, float w, float h) {
  EXPECT_FLOAT_EQ(r.x, x);
  EXPECT_FLOAT_EQ(r.y, y);
  EXPECT_FLOAT_EQ(r.w, w);
  EXPECT_FLOAT_EQ(r.h, h);
}

TEST(DockLayout, At1280x720TheColumnsLeaveTheViewInTheMiddle) {
  const DockLayout d = ComputeDockLayout(1280, 720, {});
  EXPECT_FLOAT_EQ(d.font_scale, 1.0f);
  ExpectRect(d.left, 0, 0, 290, 720);
  ExpectRect(d.right, 1280 - 330, 0, 330, 720);
  ExpectRect(d.bottom, 290, 720 - 175, 1280 - 290 - 330, 175);
  ExpectRect(d.view, 290, 0, 660, 545);
}

TEST(DockLayout, At1920x1080EverythingScalesByOneAndAHalf) {
  const DockLayout d = ComputeDockLayout(1920, 1080, {});
  EXPECT_FLOAT_EQ(d.font_scale, 1.5f);
  ExpectRect(d.left, 0, 0, 435, 1080);
  ExpectRect(d.right, 1920 - 495, 0, 495, 1080);
  ExpectRect(d.view, 435, 0, 1920 - 435 - 495, 1080 - 263);  // 262.5 rounds up
}

TEST(DockLayout, HiddenColumnsGiveTheViewTheirRoom) {
  DockState s;
  s.left_shown = false;
  DockLayout d = ComputeDockLayout(1280, 720, s);
  ExpectRect(d.view, 0, 0, 1280 - 330, 545);
  ExpectRect(d.bottom, 0, 545, 950, 175);
  s.right_shown = false;  // the strip goes with the right column
  d = ComputeDockLayout(1280, 720, s);
  EXPECT_FALSE(d.left_shown || d.right_shown || d.bottom_shown);
  ExpectRect(d.view, 0, 0, 1280, 720);
}

TEST(DockLayout, DraggedSizesAreKeptWithinTheirLimits) {
  DockState s;
  s.left_w_px = 400;
  s.bottom_h_px = 250;
  DockLayout d = ComputeDockLayout(1280, 720, s);
  EXPECT_FLOAT_EQ(d.left.w, 400);
  EXPECT_FLOAT_EQ(d.bottom.h, 250);
  EXPECT_FLOAT_EQ(d.view.w, 1280 - 400 - 330);
  // Too wide: a third of the window (426.67 px, whole: 427); too narrow: 0.6 of the default.
  s.left_w_px = 5000;
  s.right_w_px = 10;
  s.bottom_h_px = 5000;  // at most half the window's height
  d = ComputeDockLayout(1280, 720, s);
  EXPECT_FLOAT_EQ(d.left.w, 427);
  EXPECT_FLOAT_EQ(d.right.w, 0.6f * 330);
  EXPECT_FLOAT_EQ(d.bottom.h, 360);
  EXPECT_GE(d.view.w, kMinViewPx);
}

TEST(DockLayout, GlPixelsCountRowsFromTheBottom) {
  const DockLayout d = ComputeDockLayout(1280, 720, {});
  const GlPixelRect g = ToGlPixels(d.view, 720);
  EXPECT_EQ(g.left, 290);
  EXPECT_EQ(g.bottom, 175);  // the strip is below the view
  EXPECT_EQ(g.width, 660);
  EXPECT_EQ(g.height, 545);
}

TEST(DockLayout, AWindowTooSmallForColumnsShowsTheViewAlone) {
  const DockLayout d = ComputeDockLayout(320, 200, {});
  EXPECT_FLOAT_EQ(d.font_scale, 0.75f);
  EXPECT_FALSE(d.left_shown || d.right_shown || d.bottom_shown);
  ExpectRect(d.view, 0, 0, 320, 200);
  EXPECT_TRUE(d.view.Contains(0, 0));
  EXPECT_FALSE(d.view.Contains(320, 100));
}

}  // namespace
}  // namespace semdp::ui
