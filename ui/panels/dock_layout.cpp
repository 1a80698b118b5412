#include "ui/panels/dock_layout.h"

#include <algorithm>
#include <cmath>

namespace semdp::ui {

namespace {

// Default sizes at font scale 1 (a 1280x720 window), in pixels.
constexpr float kLeftW = 290, kRightW = 330, kBottomH = 175;

}  // namespace

DockLayout ComputeDockLayout(int width, int height, const DockState& s) {
  const float w = static_cast<float>(std::max(width, 1));
  const float h = static_cast<float>(std::max(height, 1));
  DockLayout d;
  d.font_scale = std::clamp(std::min(h / 720.0f, w / 1280.0f), 0.75f, 2.5f);
  d.left_shown = s.left_shown;
  d.right_shown = s.right_shown;
  d.bottom_shown = s.right_shown;
  // Each column may take up to a third of the window, and both together leave the view
  // kMinViewPx; a window too small for a useful column or strip shows the view alone.
  const float col_max = std::max(0.0f, std::min(w / 3, (w - kMinViewPx) / 2));
  auto column = [&](bool shown, float chosen, float def, float* min_w, float* max_w) {
    *min_w = 0.6f * def * d.font_scale;  // narrower is no use
    *max_w = std::max(*min_w, std::min(2.0f * def * d.font_scale, col_max));
    if (!shown || col_max < *min_w) return 0.0f;
    // Whole pixels, so that the view's rectangle is exact in GL's pixels too.
    return std::round(std::clamp(chosen > 0 ? chosen : def * d.font_scale, *min_w, *max_w));
  };
  const float lw = column(s.left_shown, s.left_w_px, kLeftW, &d.left_min_w, &d.left_max_w);
  const float rw = column(s.right_shown, s.right_w_px, kRightW, &d.right_min_w, &d.right_max_w);
  d.left_shown = lw > 0;
  d.right_shown = rw > 0;
  d.left = {0, 0, lw, h};
  d.right = {w - rw, 0, rw, h};
  const float bh_max = std::max(0.0f, std::min(h / 2, h - kMinViewPx));
  d.bottom_min_h = 0.6f * kBottomH * d.font_scale;
  d.bottom_max_h = std::max(d.bottom_min_h, std::min(2.5f * kBottomH * d.font_scale, bh_max));
  float bh = 0;
  if (d.bottom_shown && bh_max >= d.bottom_min_h)
    bh = std::round(std::clamp(s.bottom_h_px > 0 ? s.bottom_h_px : kBottomH * d.font_scale,
                               d.bottom_min_h, d.bottom_max_h));
  d.bottom_shown = bh > 0;
  d.bottom = {lw, h - bh, w - lw - rw, bh};
  d.view = {lw, 0, w - lw - rw, h - bh};
  return d;
}

GlPixelRect ToGlPixels(const PixelRect& r, int frame_height) {
  const auto px = [](float v) { return static_cast<int>(std::lround(v)); };
  return {px(r.x), frame_height - px(r.y) - px(r.h), px(r.w), px(r.h)};
}

}  // namespace semdp::ui
