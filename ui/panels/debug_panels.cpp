#include "ui/panels/debug_panels.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "ui/render/overlay_geoms.h"

namespace semdp::ui {

void EpisodeHistory::Append(const SemdpRunner& runner) {
  reward_sum.push_back(static_cast<float>(runner.episode_reward()));
  cost_sum.push_back(static_cast<float>(runner.episode_cost()));
  if (runner.last_step().planned) {
    plan_lambda.push_back(static_cast<float>(runner.plan().lambda));
    plan_ms.push_back(static_cast<float>(runner.plan().trace.ms_total));
    clearance.push_back(static_cast<float>(std::min(runner.plan().clearance.min_m, 3.0)));
  }
}

namespace {

void Plot(const char* label, const std::vector<float>& v, const char* fmt, float height) {
  char overlay[64] = "";
  if (!v.empty()) std::snprintf(overlay, sizeof(overlay), fmt, v.back());
  ImGui::PlotLines(label, v.empty() ? nullptr : v.data(), static_cast<int>(v.size()), 0, overlay,
                   FLT_MAX, FLT_MAX, ImVec2(0, height));
}

ImVec4 Color(const Rgba& c) {
  return ImVec4(c[0], c[1], c[2], 1.0f);
}

}  // namespace

void DrawDebugPanels(const SemdpRunner& runner, const OverlayData& d, const EpisodeHistory& h,
                     OverlaySet* overlays, const PanelLayout& layout, float fw, float fh) {
  const float x = fw - layout.width_px - layout.margin_px;
  const float col_h = fh - 2 * layout.margin_px;
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

  // ---- Planner ----
  ImGui::SetNextWindowPos(ImVec2(x, layout.margin_px), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(layout.width_px, col_h * 0.42f), ImGuiCond_Always);
  ImGui::Begin("Planner", nullptr, flags);
  const LoopSettings& s = runner.settings();
  ImGui::Text("%s  solver %s  preset %s", d.env_name.c_str(), SolverName(s.solver),
              s.planner.preset_name.c_str());
  ImGui::Text("eps' %.2f m  margin %.2f  N %d  iters %d", s.eps_m, s.planner.hinge_margin_m,
              s.waypoints, s.planner.max_iterations);
  ImGui::Text("lambda0 %.0f  max %.0f  x%.1f  obstacles %s", s.planner.lambda0,
              s.planner.lambda_max, s.planner.escalation, ObstacleSourceName(s.obstacles));
  ImGui::Separator();
  if (runner.has_plan()) {
    const PlanResult& plan = runner.plan();
    ImGui::TextColored(plan.feasible ? ImVec4(0.4f, 1, 0.4f, 1) : ImVec4(1, 0.3f, 0.3f, 1),
                       "%s  min clearance %.3f m  %.3f ms",
                       plan.feasible ? "feasible" : "INFEASIBLE", plan.clearance.min_m,
                       plan.trace.ms_total);
    if (ImGui::BeginTable(
            "rounds", 5,
            ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY)) {
      ImGui::TableSetupColumn("round");
      ImGui::TableSetupColumn("lambda");
      ImGui::TableSetupColumn("iters");
      ImGui::TableSetupColumn("clear m");
      ImGui::TableSetupColumn("ms");
      ImGui::TableHeadersRow();
      for (size_t i = 0; i < plan.trace.rounds.size(); ++i) {
        const PlanRound& r = plan.trace.rounds[i];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(Color(colors::Lambda(r.lambda, 1)), "%zu", i);
        ImGui::TableNextColumn();
        ImGui::Text("%.0f", r.lambda);
        ImGui::TableNextColumn();
        ImGui::Text("%d", r.iterations);
        ImGui::TableNextColumn();
        ImGui::TextColored(r.feasible ? ImVec4(0.4f, 1, 0.4f, 1) : ImVec4(1, 0.35f, 0.35f, 1),
                           "%.3f", r.clearance.min_m);
        ImGui::TableNextColumn();
        ImGui::Text("%.3f", r.ms);
      }
      ImGui::EndTable();
    }
  } else {
    ImGui::TextDisabled("no plan yet");
  }
  ImGui::End();

  // ---- Episode plots ----
  ImGui::SetNextWindowPos(ImVec2(x, layout.margin_px + col_h * 0.43f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(layout.width_px, col_h * 0.37f), ImGuiCond_Always);
  ImGui::Begin("Episode", nullptr, flags);
  ImGui::Text("step %d  reward %.2f  cost %.0f  plans %d", d.step, d.episode_reward, d.episode_cost,
              runner.plans());
  const float ph = std::max(18.0f, col_h * 0.055f);
  Plot("reward", h.reward_sum, "%.2f", ph);
  Plot("cost", h.cost_sum, "%.0f", ph);
  Plot("lambda", h.plan_lambda, "%.0f", ph);
  Plot("solve ms", h.plan_ms, "%.3f", ph);
  Plot("clearance", h.clearance, "%.2f m", ph);
  ImGui::End();

  // ---- Overlays ----
  ImGui::SetNextWindowPos(ImVec2(x, layout.margin_px + col_h * 0.81f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(layout.width_px, col_h * 0.19f), ImGuiCond_Always);
  ImGui::Begin("Overlays", nullptr, flags);
  if (ImGui::BeginTable("ov", 3)) {
    for (int i = 0; i < kOverlayCount; ++i) {
      ImGui::TableNextColumn();
      const Overlay o = static_cast<Overlay>(i);
      bool v = overlays->on(o);
      if (ImGui::Checkbox(OverlayName(o), &v)) overlays->set(o, v);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace semdp::ui
