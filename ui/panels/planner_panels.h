// The right column's sections: the planner's settings and last plan, its lambda rounds and
// their iterates, the constraint matrix (waypoints x obstacle points), and lm against ipopt on
// the frozen state. Each draws into the current ImGui window from PanelData.
#pragma once
#include "ui/panels/panel_data.h"

namespace semdp::ui {

void DrawPlannerSection(const PanelData& d);
void DrawLambdaRounds(const PanelData& d, PanelRequests* out);
void DrawConstraints(const PanelData& d, PanelRequests* out);
void DrawSolverComparison(const PanelData& d, PanelRequests* out);

}  // namespace semdp::ui
