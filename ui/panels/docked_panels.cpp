#include "ui/panels/docked_panels.h"

#include <imgui.h>

#include "ui/panels/controls_panel.h"
#include "ui/panels/episode_panels.h"
#include "ui/panels/font_atlas.h"
#include "ui/panels/planner_panels.h"

namespace semdp::ui {

namespace {

constexpr ImGuiWindowFlags kDockFlags =
    ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

// Begins a dock window at `r`; returns its size after the user's resizing this frame.
ImVec2 BeginDock(const char* name, const PixelRect& r) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
  ImGui::Begin(name, nullptr, kDockFlags);
  return ImGui::GetWindowSize();
}

void Help(const PixelRect& view) {
  ImGui::SetNextWindowPos(ImVec2(view.x + view.w / 2, view.y + view.h / 2), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::Begin("Keys and mouse (F1 closes)", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoCollapse);
  ImGui::TextUnformatted(
      "left-drag on the floor   set the subgoal (replans as it moves)\n"
      "right-drag  orbit        shift+drag  pan         scroll  zoom\n"
      "space  run / pause       right  one env step     n  one high-level step\n"
      "r      reset             enter  commit a what-if esc  cancel it\n"
      "t      top camera        f      follow camera\n"
      "tab    the left column   shift+tab  the right column and the strip\n"
      "F1     this help");
  ImGui::End();
}

}  // namespace

void DrawDockedPanels(const PanelData& d, const DockLayout& layout, OverlaySet* overlays,
                      PanelState* state, PanelRequests* out) {
  // Sharp when the caller built the atlas at this scale (UseFontScale), scaled up otherwise.
  ImGui::GetIO().FontGlobalScale = FontPxFor(layout.font_scale) / AtlasFontPx();
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.09f, 0.09f, 0.11f, 1.0f));
  if (layout.left_shown) {
    const ImVec2 size = BeginDock("##controls", layout.left);
    if (size.x != layout.left.w) state->dock.left_w_px = size.x;
    DrawControls(d, overlays, state, out);
    ImGui::End();
  }
  if (layout.right_shown) {
    const ImVec2 size = BeginDock("##planner", layout.right);
    if (size.x != layout.right.w) state->dock.right_w_px = size.x;
    const ImGuiTreeNodeFlags open = ImGuiTreeNodeFlags_DefaultOpen;
    if (!d.raw_actions_method.empty()) {
      if (ImGui::CollapsingHeader("Planner", open))
        ImGui::TextWrapped(
            "none: a %s policy acts on the env's raw actions, with no subgoal, plan, lambda or "
            "follower (no safety layer). Pick an SE-MDP policy to plan.",
            d.raw_actions_method.c_str());
    } else {
      if (ImGui::CollapsingHeader("Planner", open)) DrawPlannerSection(d);
      if (ImGui::CollapsingHeader("Lambda rounds", open)) DrawLambdaRounds(d, out);
      if (ImGui::CollapsingHeader("Constraints", open)) DrawConstraints(d, out);
      if (ImGui::CollapsingHeader("Solver comparison", open)) DrawSolverComparison(d, out);
    }
    ImGui::End();
  }
  if (layout.bottom_shown) {
    const ImVec2 size = BeginDock("##episode", layout.bottom);
    if (size.y != layout.bottom.h) state->dock.bottom_h_px = size.y;
    DrawTimeline(d, out);
    DrawEpisodePlots(d);
    ImGui::End();
  }
  ImGui::PopStyleColor();
  if (state->help) Help(layout.view);
}

}  // namespace semdp::ui
