// Where the debugger's columns sit, as plain geometry (no ImGui): a left column (controls), a
// right column (the planner's readouts) and a bottom strip between them (timeline and plots);
// the 3-D view gets the rectangle that is left. Sizes follow the window (the font scale is
// 1 at 720 pixels high); a user's resizing is kept in DockState.
#pragma once

namespace semdp::ui {

struct PixelRect {
  float x = 0, y = 0, w = 0, h = 0;  // pixels, y from the top of the window
  bool Contains(double px, double py) const {
    return px >= x && px < x + w && py >= y && py < y + h;
  }
};

// What the user chose: which parts show, and sizes they dragged (0: the default).
struct DockState {
  bool left_shown = true, right_shown = true;  // the bottom strip goes with the right column
  float left_w_px = 0, right_w_px = 0, bottom_h_px = 0;
};

struct DockLayout {
  float font_scale = 1;
  bool left_shown = true, right_shown = true, bottom_shown = true;
  PixelRect left, right, bottom, view;
  // Width the user may drag each part to (the view keeps at least kMinViewPx).
  float left_min_w = 0, left_max_w = 0, right_min_w = 0, right_max_w = 0;
  float bottom_min_h = 0, bottom_max_h = 0;
};

constexpr float kMinViewPx = 160;

// A rectangle in GL's pixels: rows counted from the bottom of a frame `frame_height` high.
struct GlPixelRect {
  int left = 0, bottom = 0, width = 0, height = 0;
};
GlPixelRect ToGlPixels(const PixelRect& r, int frame_height);

// Precondition: width, height >= 1. Every rectangle is in whole pixels.
DockLayout ComputeDockLayout(int width, int height, const DockState& state);

}  // namespace semdp::ui
