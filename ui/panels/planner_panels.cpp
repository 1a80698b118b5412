#include "ui/panels/planner_panels.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "engine/planner/least_squares.h"
#include "ui/render/overlay_geoms.h"

namespace semdp::ui {

namespace {

const ImVec4 kGood(0.4f, 1, 0.4f, 1), kBad(1, 0.35f, 0.35f, 1), kBusy(1, 0.8f, 0.2f, 1);

ImVec4 Color(const Rgba& c) {
  return ImVec4(c[0], c[1], c[2], 1.0f);
}

}  // namespace

void DrawPlannerSection(const PanelData& d) {
  const LoopSettings& s = d.settings;
  ImGui::TextWrapped("%s  solver %s  preset %s", d.frame ? d.frame->env_name.c_str() : "",
                     SolverName(s.solver), s.planner.preset_name.c_str());
  ImGui::TextWrapped("eps' %.2f m  margin %.2f m  N %d  iters %d", s.eps_m,
                     s.planner.hinge_margin_m, s.waypoints, s.planner.max_iterations);
  ImGui::TextWrapped("lambda0 %.0f  max %.0f  x%.1f  obstacles %s", s.planner.lambda0,
                     s.planner.lambda_max, s.planner.escalation, ObstacleSourceName(s.obstacles));
  if (d.planning)
    ImGui::TextColored(kBusy, "planning %.0f ms: showing the last plan", d.planning_ms);
  if (d.plan == nullptr) {
    ImGui::TextDisabled("no plan yet");
    return;
  }
  const PlanResult& plan = *d.plan;
  ImGui::TextColored(plan.feasible ? kGood : kBad, "%s  clearance %.3f m  %.2f ms",
                     plan.feasible ? "feasible" : "INFEASIBLE", plan.clearance.min_m,
                     plan.trace.ms_total);
  if (!plan.trace.stopped.empty())
    ImGui::TextColored(kBusy, "stopped early: %s", plan.trace.stopped.c_str());
}

void DrawLambdaRounds(const PanelData& d, PanelRequests* out) {
  if (d.plan == nullptr) {
    ImGui::TextDisabled("no plan yet");
    return;
  }
  const PlanResult& plan = *d.plan;
  const int n = static_cast<int>(plan.trace.rounds.size());
  const int sel = d.selected_round < n ? d.selected_round : -1;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("pick a round, then an iterate: cyan in the scene");
  ImGui::PopStyleColor();
  const ImGuiTableFlags flags =
      ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("rounds", 5, flags)) {
    for (const char* h : {"round", "lambda", "iters", "clear m", "ms"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (int i = 0; i < n; ++i) {
      const PlanRound& r = plan.trace.rounds[i];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      char label[32];
      std::snprintf(label, sizeof(label), "%d", i);
      ImGui::PushStyleColor(ImGuiCol_Text, Color(colors::Lambda(r.lambda, 1)));
      if (ImGui::Selectable(label, sel == i, ImGuiSelectableFlags_SpanAllColumns))
        out->select = std::array<int, 2>{sel == i ? -1 : i, -1};
      ImGui::PopStyleColor();
      ImGui::TableNextColumn();
      ImGui::Text("%.0f", r.lambda);
      ImGui::TableNextColumn();
      ImGui::Text("%d", r.iterations);
      ImGui::TableNextColumn();
      ImGui::TextColored(r.feasible ? kGood : kBad, "%.3f", r.clearance.min_m);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", r.ms);
    }
    ImGui::EndTable();
  }
  if (sel < 0) return;
  const PlanRound& r = plan.trace.rounds[sel];
  const int iterates = static_cast<int>(r.iterates.size());
  if (iterates == 0) {
    ImGui::TextDisabled("%s: per-iteration data not recorded",
                        r.ipopt_status.empty() ? "lm" : "ipopt");
    return;
  }
  int it = d.selected_iterate >= 0 ? std::min(d.selected_iterate, iterates - 1) : r.best_iterate;
  if (ImGui::SliderInt("iterate", &it, 0, iterates - 1))
    out->select = std::array<int, 2>{sel, std::clamp(it, 0, iterates - 1)};
  const CostTerms& c = r.iterates[it].cost;
  ImGui::TextWrapped("cost %.4g = start %.3g + end %.3g + prior %.3g + hinge %.3g%s", c.total(),
                     c.start, c.end, c.prior, c.hinge, it == r.best_iterate ? " (best)" : "");
}

void DrawConstraints(const PanelData& d, PanelRequests* out) {
  if (d.plan == nullptr || d.problem == nullptr) {
    ImGui::TextDisabled("no plan yet");
    return;
  }
  const PlanResult& plan = *d.plan;
  const PlanProblem& problem = *d.problem;
  const int nw = static_cast<int>(plan.waypoints_ego.size());
  const int no = static_cast<int>(problem.obstacles.size());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("rows: waypoints, columns: obstacle points; red violated, orange within 5 cm");
  ImGui::PopStyleColor();
  if (no == 0) {
    ImGui::TextDisabled("no obstacle points");
    return;
  }
  // Square cells that fit the column's width; the matrix is at most 12 em high.
  const float room_w = ImGui::GetContentRegionAvail().x - 4;
  const float room_h = 12 * ImGui::GetFontSize();
  const float cell = std::max(
      2.0f, std::min({9.0f * ImGui::GetFontSize() / 13, room_w / no, room_h / std::max(nw, 1)}));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 o = ImGui::GetCursorScreenPos();
  for (int j = 0; j < nw; ++j)
    for (int k = 0; k < no; ++k) {
      const double slack = (plan.waypoints_ego[j] - problem.obstacles[k]).norm() - problem.eps_m;
      ImU32 col;
      if (slack < -kFeasibilityToleranceM) {
        col = IM_COL32(230, 40, 40, 255);
      } else if (slack < 0.05) {
        col = IM_COL32(255, 150, 20, 255);
      } else {
        const int g = static_cast<int>(60 + 150 * std::min(1.0, slack / 2.0));
        col = IM_COL32(40, g, 60, 255);
      }
      const ImVec2 a(o.x + k * cell, o.y + j * cell), b(a.x + cell - 1, a.y + cell - 1);
      dl->AddRectFilled(a, b, col);
    }
  ImGui::InvisibleButton("matrix", ImVec2(cell * no, cell * nw));
  if (!ImGui::IsItemHovered()) return;
  const ImVec2 m = ImGui::GetMousePos();
  const int k = static_cast<int>((m.x - o.x) / cell), j = static_cast<int>((m.y - o.y) / cell);
  if (j < 0 || j >= nw || k < 0 || k >= no) return;
  out->hover_waypoint = j;
  out->hover_obstacle = k;
  ImGui::SetTooltip("waypoint %d, obstacle point %d: clearance - eps' = %.3f m", j, k,
                    (plan.waypoints_ego[j] - problem.obstacles[k]).norm() - problem.eps_m);
}

void DrawSolverComparison(const PanelData& d, PanelRequests* out) {
  ImGui::BeginDisabled(!d.interactive || d.plan == nullptr);
  if (ImGui::Button("plan this state with both")) out->compare = true;
  ImGui::EndDisabled();
  const bool valid = d.compare_lm != nullptr && d.compare_ipopt != nullptr;
  if (valid && d.interactive) {
    ImGui::SameLine();
    if (ImGui::Button("clear")) out->clear_compare = true;
  }
  if (d.comparing) ImGui::TextColored(kBusy, "planning ...");
  if (!valid) {
    if (!d.comparing) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      ImGui::TextWrapped("lm and ipopt from a cold start, drawn as ghosts");
      ImGui::PopStyleColor();
    }
    return;
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("cmp", 5, flags)) return;
  for (const char* h : {"", "objective", "clear m", "iters", "ms"}) ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  int row = 0;
  for (const PlanResult* r : {d.compare_lm, d.compare_ipopt}) {
    int iters = 0;
    for (const PlanRound& rr : r->trace.rounds) iters += rr.iterations;
    const double objective = r->trace.rounds.empty() ? 0
                                                     : r->trace.rounds.back().cost.end +
                                                           r->trace.rounds.back().cost.prior;
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextColored(row == 0 ? ImVec4(1, 0.6f, 0.1f, 1) : ImVec4(0.6f, 0.3f, 1, 1), "%s",
                       r->trace.solver.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.4g", objective);
    ImGui::TableNextColumn();
    ImGui::TextColored(r->feasible ? kGood : kBad, "%.3f", r->clearance.min_m);
    ImGui::TableNextColumn();
    ImGui::Text("%d", iters);
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", r->trace.ms_total);
    ++row;
  }
  ImGui::EndTable();
}

}  // namespace semdp::ui
