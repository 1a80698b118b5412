#include "ui/panels/panel_data.h"

namespace semdp::ui {

PanelData PanelDataFromRunner(const SemdpRunner& runner, const OverlayData& frame,
                              const EpisodeHistory& history) {
  PanelData d;
  d.frame = &frame;
  d.history = &history;
  d.settings = runner.settings();
  d.robot = runner.env().spec().robot;
  d.follower_name = runner.follower_name();
  if (runner.has_plan()) {
    d.plan = &runner.plan();
    d.problem = &runner.problem();
  }
  d.plans = runner.plans();
  d.seed = 0;
  d.policy_name = frame.policy_name;
  d.current_step = runner.env().step_count();
  d.timeline_steps = d.current_step + 1;
  return d;
}

PanelData PanelDataFromRawActions(const Env& env, const std::string& method,
                                  const OverlayData& frame, const EpisodeHistory& history) {
  PanelData d;
  d.frame = &frame;
  d.history = &history;
  d.raw_actions_method = method;
  d.robot = env.spec().robot;
  d.follower_name = "none";
  d.policy_name = frame.policy_name;
  d.current_step = env.step_count();
  d.timeline_steps = d.current_step + 1;
  return d;
}

}  // namespace semdp::ui
