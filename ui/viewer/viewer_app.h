// The interactive viewer and planning debugger: the SE-MDP loop running live in a window, drawn
// by the same SceneRenderer and panels as the headless commands. Wired as
// input -> Update -> Render (scene) -> BuildGui (panels on top) by main.cpp.
//
// Sections: config and persisted settings | ViewerApp (input, update, GUI, render, logging).
#pragma once
#include <mujoco/mujoco.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include "engine/loop/semdp_runner.h"
#include "engine/planner/plan_worker.h"
#include "ui/panels/debug_panels.h"
#include "ui/render/scene_renderer.h"

namespace semdp::ui {

// Settings that persist between runs (~/.config/semdp/viewer.json).
struct PersistedSettings {
  std::string overlays = "all";
  std::string camera = "follow";
  std::string policy = "scripted";  // mouse | scripted | random
  double eps_m = 0.5;
  std::string solver = "lm";
  int window_w = 1280, window_h = 720;
  static std::string Path();
  static PersistedSettings Load();  // defaults when missing; a corrupt file is a warning
  void Save() const;
};

struct ViewerConfig {
  std::string env = "PointPush1";
  uint64_t seed = 0;
  std::string log_path;       // one JSON line per frame when set
  bool quality = false;       // shadows, reflections, MSAA: about 5x slower under llvmpipe
  std::string follower_path;  // a train-follower checkpoint; empty: analytic (Ant: shipped)
  double tracking_min_dist_m = kTrackingMinDistM;  // d_min
};

// What a mouse drag on the floor is doing.
struct SubgoalDrag {
  bool active = false;
  bool preview = false;        // started while paused: a what-if until Enter / Esc
  Vec2 before = Vec2::Zero();  // subgoal (world) before the drag, to cancel
  bool had_plan = false;
};

class ViewerApp {
 public:
  ViewerApp(const ViewerConfig& config, const PersistedSettings& settings, int width, int height);
  ~ViewerApp();

  // ---- input (window pixels, y from the top) ----
  void MouseButton(bool left, bool down, double x, double y, bool shift);
  void MouseMove(double x, double y);
  void Scroll(double dy);
  void Key(const std::string& name);                            // the names of input_script.h
  void Set(const std::string& name, const std::string& value);  // throws on bad values
  void Resize(int width, int height);

  // ---- frame ----
  // Installs a finished plan and, with `advance`, steps the simulation when running (a script
  // holds it back while its next event waits for a plan).
  void Update(bool advance = true);
  void Render();    // scene into the window's framebuffer (before BuildGui)
  void BuildGui();  // ImGui widgets (inside an ImGui frame)
  // Puts the --log file in place (until then it is LOG.partial, removed if the run fails).
  void FinishLog();
  void LogFrame(int frame);

  bool paused() const { return paused_; }
  // A plan is being made on the worker thread (the scene shows the last finished one).
  bool planning() const { return pending_id_ != 0 || compare_.waiting > 0; }
  void set_frame_ms(double ms) { frame_ms_ = ms; }
  PersistedSettings settings() const;
  SemdpRunner& runner() { return *runner_; }

 private:
  class MousePolicy;
  void ApplySettings();
  void ResetEpisode();
  bool FloorPoint(double x, double y, Vec2* world);
  void SetSubgoalFromMouse(const Vec2& world);
  void SwitchPolicy(const std::string& name);
  void AdoptPolicyName(const std::string& name);  // policy_name_ (and checkpoint_ for files)

  // Plans on the worker: a new high-level step (the policy's next subgoal) or a replan of the
  // current one; the newest request wins. PollPlan installs a finished plan.
  // `record`: the plan is put on the timeline at its step (interactive plans; the loop's own
  // plans are recorded with the step after them, as the loop does it).
  void RequestPlan(bool new_high_step, bool record = true);
  void PollPlan();
  void PollComparison();
  void DropPlan();  // cancels the pending plan (reset, scrub, switch)

  void SwitchEnv(const std::string& name);  // another environment or robot, same window
  void StepOnce();                          // one env step, recorded on the timeline
  void Record();                            // the current state as timeline_[step]
  void ScrubTo(int step);                   // show (and continue from) a recorded step
  void TimelinePanel();
  void CompareSolvers();
  void DebuggerPanels();

  ViewerConfig config_;
  PersistedSettings persisted_;
  int width_, height_;
  std::unique_ptr<Env> env_;
  std::unique_ptr<SubgoalPolicy> policy_;
  std::unique_ptr<MousePolicy> mouse_policy_;
  std::string policy_name_;
  std::string checkpoint_;                     // a trained policy given with --policy PATH
  std::vector<std::string> shipped_policies_;  // assets/policies/*.bin
  std::unique_ptr<SemdpRunner> runner_;
  LoopSettings loop_;
  std::unique_ptr<SceneRenderer> renderer_;
  OverlaySet overlays_;
  EpisodeHistory history_;
  bool paused_ = false, help_ = false;
  int speed_ = 1;  // env steps per frame
  SubgoalDrag drag_;
  bool rotating_ = false, panning_ = false;
  double last_x_ = 0, last_y_ = 0;
  FILE* log_ = nullptr;  // writes log_path_ + ".partial" until FinishLog
  std::string log_path_;
  uint64_t seed_ = 0;
  // Debugger selections: a lambda round and iterate, a hovered constraint, a comparison.
  int sel_round_ = -1, sel_iter_ = -1, hover_wp_ = -1, hover_ob_ = -1;
  struct Comparison {
    bool valid = false, just_made = false;
    int waiting = 0;  // plans still being made on the comparison workers
    PlanResult a, b;
  } compare_;
  PlanWorker compare_lm_, compare_ipopt_;  // the two backends side by side, off the UI thread
  std::string env_error_;
  // The episode so far, one snapshot per env step (timeline_[t]: after t steps).
  std::vector<RunnerSnapshot> timeline_;
  OverlayData frame_data_;  // built once per frame by Render, read by BuildGui
  // Planning off the UI thread: the UI never waits on a solver.
  PlanWorker worker_;
  long long pending_id_ = 0;       // the request whose plan is awaited; 0: none
  bool pending_new_high_ = false;  // it starts a high-level step
  bool pending_record_ = false;
  double pending_since_s_ = 0;
  int queued_steps_ = 0;  // single steps asked for (keys) while a plan was pending
  double frame_ms_ = 0;   // the last frame's wall time (main.cpp measures it)
  // Text fields of the Controls panel (members, so they belong to this viewer).
  std::array<char, 32> env_field_{};
  std::array<char, 256> follower_field_{};
};

}  // namespace semdp::ui
