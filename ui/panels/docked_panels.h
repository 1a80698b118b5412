// The debugger's docked layout in one call: the left column (controls), the right column
// (Planner, Lambda rounds, Constraints, Solver comparison) and the bottom strip (timeline and
// plots) at the rectangles of ComputeDockLayout, the 3-D view left free. The viewer and the
// headless --ui frames both draw through here.
#pragma once
#include "ui/panels/dock_layout.h"
#include "ui/panels/panel_data.h"

namespace semdp::ui {

// Inside an ImGui frame, at `layout` (ComputeDockLayout of state->dock, computed once per frame
// by the caller, who also draws the scene in its view, and calls UseFontScale(layout.font_scale)
// before the frame for sharp text). A column the user resized is kept in state->dock (used from
// the next frame on).
void DrawDockedPanels(const PanelData& d, const DockLayout& layout, OverlaySet* overlays,
                      PanelState* state, PanelRequests* out);

}  // namespace semdp::ui
