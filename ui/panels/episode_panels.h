// The bottom strip: the episode timeline (scrub to any recorded step, jump between bookmarks)
// and the episode's plots (reward, cost, lambda, solve time, clearance).
#pragma once
#include "ui/panels/panel_data.h"

namespace semdp::ui {

void DrawTimeline(const PanelData& d, PanelRequests* out);
void DrawEpisodePlots(const PanelData& d);

}  // namespace semdp::ui
