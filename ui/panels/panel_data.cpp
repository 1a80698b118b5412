#include "ui/panels/panel_data.h"

namespace semdp::ui {

namespace {

// What the environment alone gives: the frame, the episode so far, the robot and the step.
PanelData PanelDataFromEnv(const Env& env, const OverlayData& frame,
                           const EpisodeHistory& history) {
  PanelData d;
  d.frame = &frame;
  d.history = &history;
  d.robot = env.spec().robot;
  d.policy_name = frame.policy_name;
  d.current_step = env.step_count();
  d.timeline_steps = d.current_step + 1;
  return d;
}

}  // namespace

PanelData PanelDataFromRunner(const SemdpRunner& runner, const OverlayData& frame,
                              const EpisodeHistory& history) {
  PanelData d = PanelDataFromEnv(runner.env(), frame, history);
  d.settings = runner.settings();
  d.follower_name = runner.follower_name();
  if (runner.has_plan()) {
    d.plan = &runner.plan();
    d.problem = &runner.problem();
  }
  d.plans = runner.plans();
  return d;
}

PanelData PanelDataFromRawActions(const Env& env, const std::string& method,
                                  const OverlayData& frame, const EpisodeHistory& history) {
  PanelData d = PanelDataFromEnv(env, frame, history);
  d.raw_actions_method = method;
  d.follower_name = "none";
  return d;
}

}  // namespace semdp::ui
