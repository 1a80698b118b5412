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

PanelData PanelDataFrom(const EpisodeDriver& driver, const OverlayData& frame) {
  PanelData d = PanelDataFromEnv(driver.env(), frame, driver.history());
  const SemdpRunner* loop = driver.loop();
  if (loop == nullptr) {  // a baseline on raw actions
    d.raw_actions_method = driver.method();
    d.follower_name = "none";
    return d;
  }
  d.settings = loop->settings();
  d.follower_name = loop->follower_name();
  if (loop->has_plan()) {
    d.plan = &loop->plan();
    d.problem = &loop->problem();
  }
  d.plans = loop->plans();
  return d;
}

}  // namespace semdp::ui
