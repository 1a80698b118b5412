#include "ui/panels/controls_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <filesystem>
#include <iterator>

#include "engine/core/error.h"
#include "engine/loop/loop_controls.h"

namespace semdp::ui {

namespace {

const ImVec4 kBusy(1, 0.8f, 0.2f, 1), kBad(1, 0.3f, 0.3f, 1);

// The sliders of one group of the loop's controls (this robot's); true when one moved.
bool ControlSliders(ControlGroup group, Robot robot, LoopSettings* s) {
  bool changed = false;
  for (const LoopControl& c : LoopControls()) {
    if (c.group != group || (c.applies != nullptr && !c.applies(robot))) continue;
    const double v = c.get(*s);
    bool moved = false;
    double next = v;
    if (c.integer) {
      int i = static_cast<int>(v);
      moved = ImGui::SliderInt(c.label, &i, static_cast<int>(c.slider_lo),
                               static_cast<int>(c.slider_hi));
      next = i;
    } else {
      float f = static_cast<float>(v);
      moved = ImGui::SliderFloat(c.label, &f, static_cast<float>(c.slider_lo),
                                 static_cast<float>(c.slider_hi),
                                 v == 0 && c.zero_means != nullptr ? c.zero_means : c.format);
      next = f;
    }
    if (!moved) continue;
    // Ctrl+click can type any number; the table's limits decide, as for a script.
    try {
      SetLoopControl(c, next, s);
      changed = true;
    } catch (const Error&) {
    }
  }
  return changed;
}

// An early end (a flip) stands out; the time limit is the usual end.
ImVec4 EndColor(EpisodeEnd end) {
  return EndedEarly(end) ? kBusy : ImGui::GetStyleColorVec4(ImGuiCol_Text);
}

EpisodeEnd EndOf(const PanelData& d) {
  return d.frame != nullptr ? d.frame->episode_end : EpisodeEnd::kNotEnded;
}

void RunSection(const PanelData& d, PanelRequests* out) {
  if (!d.interactive) {  // a recorded frame: its place in the episode, no buttons to press
    ImGui::Text("step %d of the episode, seed %llu", d.current_step,
                static_cast<unsigned long long>(d.seed));
    if (const EpisodeEnd end = EndOf(d); end != EpisodeEnd::kNotEnded)
      ImGui::TextColored(EndColor(end), "ended:\n%s", EpisodeEndText(end).c_str());
    return;
  }
  const float w = ImGui::GetContentRegionAvail().x;
  const ImVec2 half((w - ImGui::GetStyle().ItemSpacing.x) / 2, 0);
  if (ImGui::Button(d.paused ? "Run (space)" : "Pause (space)", half)) out->toggle_pause = true;
  ImGui::SameLine();
  if (ImGui::Button("Reset (r)", half)) out->reset = true;
  if (ImGui::Button("Env step (right)", half)) out->step_env = true;
  ImGui::SameLine();
  if (ImGui::Button("High step (n)", half)) out->step_high = true;
  int speed = d.speed;
  if (ImGui::SliderInt("steps / frame", &speed, 1, 20)) out->speed = speed;
  if (d.frames_per_s > 0)
    ImGui::Text("%.0f frames/s   step %d", d.frames_per_s, d.current_step);
  else
    ImGui::Text("step %d", d.current_step);
  // What a run does at an episode's end: an early end (a flip) is easily missed at speed.
  int at_end = static_cast<int>(d.at_end);
  const char* at_end_labels[] = {"next episode", "pause if early", "pause"};
  static_assert(std::size(at_end_labels) == std::size(kAtEpisodeEnds));
  if (ImGui::Combo("at end", &at_end, at_end_labels, static_cast<int>(std::size(at_end_labels))))
    out->at_end = kAtEpisodeEnds[at_end];
  if (const EpisodeEnd end = EndOf(d); end != EpisodeEnd::kNotEnded)  // in lines: narrow column
    ImGui::TextColored(EndColor(end), "ended at step %d:\n%s\nspace: the next seed", d.current_step,
                       EpisodeEndText(end).c_str());
  if (d.previewing) ImGui::TextColored(kBusy, "what-if: Enter commits, Esc cancels");
}

void EnvironmentSection(const PanelData& d, PanelState* state, PanelRequests* out) {
  if (!d.interactive) {
    ImGui::TextUnformatted(d.frame != nullptr ? d.frame->env_name.c_str() : "");
    return;
  }
  ImGui::InputText("##env", state->env_field.data(), state->env_field.size());
  ImGui::SameLine();
  if (ImGui::Button("switch")) out->env = std::string(state->env_field.data());
  int seed = static_cast<int>(std::min<uint64_t>(d.seed, 1u << 30));
  if (ImGui::InputInt("seed", &seed)) out->seed = static_cast<uint64_t>(std::max(0, seed));
  if (!d.error.empty()) ImGui::TextColored(kBad, "%s", d.error.c_str());
}

void PolicySection(const PanelData& d, PanelRequests* out) {
  // The labels are the choices' short forms (a checkpoint's file name), one per choice.
  int current = -1;
  for (size_t i = 0; i < d.policy_choices.size(); ++i)
    if (d.policy_choices[i] == d.policy_name) current = static_cast<int>(i);
  const bool labelled = d.policy_labels.size() == d.policy_choices.size();
  const std::string preview = current >= 0 && labelled
                                  ? d.policy_labels[current]
                                  : std::filesystem::path(d.policy_name).filename().string();
  // The whole column's width: policy file names differ at their end (seed0, seed1), which a
  // labelled combo cut off. The section's header names it; hovering shows the full path.
  ImGui::SetNextItemWidth(-FLT_MIN);
  const bool open = ImGui::BeginCombo("##subgoals", preview.c_str());
  if (!open && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", d.policy_name.c_str());
  if (open) {
    for (size_t i = 0; labelled && i < d.policy_choices.size(); ++i)
      if (ImGui::Selectable(d.policy_labels[i].c_str(), static_cast<int>(i) == current))
        out->policy = d.policy_choices[i];
    ImGui::EndCombo();
  }
  if (!d.interactive) return;
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(d.raw_actions_method.empty()
                         ? "or left-drag on the floor: the mouse picks"
                         : "a baseline picks raw actions, not subgoals: nothing to drag");
  ImGui::PopStyleColor();
}

// Returns true when a setting changed (`s` then holds the edit).
bool PlannerSection(const PanelData& d, LoopSettings* s, PanelRequests* out) {
  bool changed = false;
  int solver = s->solver == SolverKind::kLm ? 0 : 1;
  const char* solvers[] = {"lm", "ipopt"};
  if (ImGui::Combo("solver", &solver, solvers, 2)) {
    s->solver = solver == 0 ? SolverKind::kLm : SolverKind::kIpopt;
    changed = true;
  }
  if (ControlSliders(ControlGroup::kPlanner, d.robot, s)) {
    s->planner.lambda_max = std::max(s->planner.lambda_max, s->planner.lambda0);
    changed = true;
  }
  int init = static_cast<int>(s->planner.init);
  const char* inits[] = {"cold", "straight", "warm"};
  if (ImGui::Combo("init", &init, inits, 3)) {
    s->planner.init = static_cast<InitMode>(init);
    changed = true;
  }
  int obs = s->obstacles == ObstacleSource::kLidar ? 0 : 1;
  const char* sources[] = {"lidar", "truth"};
  if (ImGui::Combo("obstacles", &obs, sources, 2)) {
    s->obstacles = obs == 0 ? ObstacleSource::kLidar : ObstacleSource::kTruth;
    changed = true;
  }
  if (d.planning) {
    ImGui::TextColored(kBusy, "planning %.0f ms", d.planning_ms);
    ImGui::SameLine();
    if (ImGui::SmallButton("cancel")) out->cancel_plan = true;
  }
  return changed;
}

bool FollowerSection(const PanelData& d, LoopSettings* s, PanelState* state) {
  bool changed = ControlSliders(ControlGroup::kFollower, d.robot, s);
  if (!d.interactive) {
    ImGui::TextWrapped("%s", d.follower_name.c_str());
    return changed;
  }
  ImGui::InputText("##follower", state->follower_field.data(), state->follower_field.size());
  ImGui::SameLine();
  if (ImGui::Button(s->follower_path.empty() ? "learned" : "analytic")) {
    s->follower_path = s->follower_path.empty() ? std::string(state->follower_field.data()) : "";
    changed = true;
  }
  ImGui::TextWrapped("%s", d.follower_name.c_str());
  return changed;
}

void OverlaySection(OverlaySet* overlays) {
  if (!ImGui::BeginTable("ov", 3)) return;
  for (int i = 0; i < kOverlayCount; ++i) {
    ImGui::TableNextColumn();
    const Overlay o = static_cast<Overlay>(i);
    bool v = overlays->on(o);
    if (ImGui::Checkbox(OverlayName(o), &v)) overlays->set(o, v);
  }
  ImGui::EndTable();
}

}  // namespace

void DrawControls(const PanelData& d, OverlaySet* overlays, PanelState* state, PanelRequests* out) {
  // Every label keeps the room of the longest one beside its widget, so none is cut off.
  ImGui::PushItemWidth(
      -(ImGui::CalcTextSize("steps / frame").x + ImGui::GetStyle().ItemInnerSpacing.x));
  const ImGuiTreeNodeFlags open = ImGuiTreeNodeFlags_DefaultOpen;
  if (ImGui::CollapsingHeader("Run", open)) RunSection(d, out);
  if (ImGui::CollapsingHeader("Environment", open)) EnvironmentSection(d, state, out);
  if (ImGui::CollapsingHeader("Subgoal policy", open)) PolicySection(d, out);
  LoopSettings edited = d.settings;
  bool changed = false;
  // A baseline has no planner or follower: their settings wait for an SE-MDP policy.
  if (d.raw_actions_method.empty()) {
    if (ImGui::CollapsingHeader("Planner settings", open))
      changed |= PlannerSection(d, &edited, out);
    if (ImGui::CollapsingHeader("Follower")) changed |= FollowerSection(d, &edited, state);
  }
  if (ImGui::CollapsingHeader("Overlays", open)) OverlaySection(overlays);
  ImGui::PopItemWidth();
  if (changed) {
    edited.planner.preset_name = "custom";
    out->settings = std::move(edited);
  }
}

}  // namespace semdp::ui
