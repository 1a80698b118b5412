#include "ui/panels/episode_panels.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <span>

namespace semdp::ui {

void DrawTimeline(const PanelData& d, PanelRequests* out) {
  const int n = d.timeline_steps;
  const OverlayData* f = d.frame;
  const bool loop = d.raw_actions_method.empty();  // a baseline makes no plans
  ImGui::Text(
      loop ? "step %d  reward %.2f  cost %.0f  plans %d" : "step %d  reward %.2f  cost %.0f",
      d.current_step, f ? f->episode_reward : 0.0, f ? f->episode_cost : 0.0, d.plans);
  if (n == 0) return;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  int t = std::clamp(d.current_step, 0, n - 1);
  if (ImGui::SliderInt("##step", &t, 0, n - 1, "scrub: step %d")) out->scrub_to = t;
  // Bookmarks: the previous and the next step with each mark.
  if (d.marks == nullptr) return;
  static_assert(static_cast<int>(TimelineMark::kCost) == 0);
  for (int kind = 0; kind < (loop ? kTimelineMarkCount : 1); ++kind) {
    const std::vector<int>& m = (*d.marks)[kind];
    int prev = -1, next = -1;
    for (int s : m) {
      if (s < d.current_step) prev = s;
      if (s > d.current_step && next < 0) next = s;
    }
    ImGui::PushID(kind);
    if (kind > 0) ImGui::SameLine(0, 2 * ImGui::GetFontSize());
    ImGui::BeginDisabled(prev < 0);
    if (ImGui::ArrowButton("prev", ImGuiDir_Left)) out->scrub_to = prev;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Text("%s %zu", TimelineMarkName(static_cast<TimelineMark>(kind)), m.size());
    ImGui::SameLine();
    ImGui::BeginDisabled(next < 0);
    if (ImGui::ArrowButton("next", ImGuiDir_Right)) out->scrub_to = next;
    ImGui::EndDisabled();
    ImGui::PopID();
  }
}

void DrawEpisodePlots(const PanelData& d) {
  if (d.history == nullptr) return;
  const EpisodeHistory& h = *d.history;
  struct Series {
    const char* name;
    const std::vector<float>* v;
    const char* fmt;
  };
  const Series series[] = {{"reward", &h.reward_sum, "%.2f"},
                           {"cost", &h.cost_sum, "%.0f"},
                           {"lambda", &h.plan_lambda, "%.0f"},
                           {"solve ms", &h.plan_ms, "%.2f"},
                           {"clearance m", &h.clearance, "%.2f"}};
  // The plots fill the rest of the strip: a title line above each.
  const float avail = ImGui::GetContentRegionAvail().y;
  const float plot_h =
      std::max(avail - ImGui::GetTextLineHeightWithSpacing() - 2 * ImGui::GetStyle().CellPadding.y -
                   ImGui::GetStyle().ItemSpacing.y - 4,
               2 * ImGui::GetFontSize());
  // A baseline has the first two only (the others are per plan).
  const int shown = d.raw_actions_method.empty() ? 5 : 2;
  if (!ImGui::BeginTable("plots", shown, ImGuiTableFlags_SizingStretchSame)) return;
  for (const Series& s : std::span(series, shown)) {
    ImGui::TableNextColumn();
    char head[64];
    std::snprintf(head, sizeof(head), "%s  ", s.name);
    const size_t len = std::char_traits<char>::length(head);
    if (!s.v->empty()) std::snprintf(head + len, sizeof(head) - len, s.fmt, s.v->back());
    ImGui::TextUnformatted(head);
    ImGui::PushID(s.name);
    ImGui::PlotLines("##plot", s.v->empty() ? nullptr : s.v->data(), static_cast<int>(s.v->size()),
                     0, nullptr, FLT_MAX, FLT_MAX,
                     ImVec2(ImGui::GetContentRegionAvail().x, plot_h));
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace semdp::ui
