// The planning debugger's panels, drawn with Dear ImGui from plain data. The same code runs
// in the viewer and in headless screenshots and videos (--ui).
#pragma once
#include <vector>

#include "engine/loop/semdp_runner.h"
#include "ui/render/overlay_data.h"
#include "ui/render/overlay_set.h"

namespace semdp::ui {

// Per-episode series for the plots, appended once per env step / per plan.
struct EpisodeHistory {
  std::vector<float> reward_sum, cost_sum;             // per env step
  std::vector<float> plan_lambda, plan_ms, clearance;  // per plan
  void Clear() { *this = {}; }
  void Append(const SemdpRunner& runner);  // after runner.Step()
};

// Where the panels sit: a column at the right edge of the frame.
struct PanelLayout {
  float width_px = 330;
  float margin_px = 6;
};

// Draws the panels inside an ImGui frame. `overlays` is shown with checkboxes (and changed
// when a user clicks one, in the viewer).
void DrawDebugPanels(const SemdpRunner& runner, const OverlayData& data,
                     const EpisodeHistory& history, OverlaySet* overlays, const PanelLayout& layout,
                     float frame_width, float frame_height);

}  // namespace semdp::ui
