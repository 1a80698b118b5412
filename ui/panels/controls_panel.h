// The left column: run controls, environment and seed, the subgoal policy, the planner's
// settings (solver, eps', lambda, ...), the follower, and the overlays.
#pragma once
#include "ui/panels/panel_data.h"

namespace semdp::ui {

void DrawControls(const PanelData& d, OverlaySet* overlays, PanelState* state, PanelRequests* out);

}  // namespace semdp::ui
