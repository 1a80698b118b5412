// The viewer's session without a window: the SE-MDP loop (or a baseline's actor on raw
// actions), run / pause / step, the subgoal drag and its what-if preview, the episode timeline,
// the settings, plans on a worker thread and the solver comparison. No GL, GLFW or ImGui: the
// window (ui/viewer) turns pointer pixels into floor points and keys into ViewerKey, and draws what
// this holds; the unit tests drive it directly.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/json.h"
#include "engine/env/episode_end.h"
#include "engine/loop/episode_driver.h"
#include "engine/loop/semdp_runner.h"
#include "engine/planner/plan_worker.h"
#include "ui/session/viewer_keys.h"

namespace semdp::ui {

// A plan that takes longer is stopped and its last iterate shown (ipopt on a hard state took
// about 1 s; the lm planner takes milliseconds).
constexpr double kViewerPlanTimeLimitS = 2.0;

struct SessionConfig {
  std::string env = "PointPush1";
  uint64_t seed = 0;
  std::string policy = "scripted";  // mouse | scripted | random | a checkpoint (or a baseline's)
  LoopSettings loop;                // its load_follower is set by the session
  // loop.follower_path was chosen by the user (--follower): a checkpoint's recorded follower
  // does not replace it. Editing the follower in the panel pins it too.
  bool follower_pinned = false;
  AtEpisodeEnd at_end = AtEpisodeEnd::kPauseIfEarly;
};

// What a mouse drag on the floor is doing.
struct SubgoalDrag {
  bool active = false;
  bool preview = false;        // started while paused: a what-if until Enter / Esc
  Vec2 before = Vec2::Zero();  // subgoal (world) before the drag, to cancel
  bool had_plan = false;
};

// lm and ipopt on the same frozen state.
struct SolverComparison {
  bool valid = false;
  int waiting = 0;  // plans still being made
  PlanResult lm, ipopt;
};

class ViewerSession {
 public:
  // Throws semdp::Error for an unknown environment, a bad policy or follower.
  explicit ViewerSession(const SessionConfig& config);
  ~ViewerSession();
  ViewerSession(const ViewerSession&) = delete;
  ViewerSession& operator=(const ViewerSession&) = delete;

  // ---- input ----
  // Session keys (pause, steps, reset, commit, cancel); false for the view's own keys.
  bool Key(ViewerKey key);
  // A named control (eps, lambda0, lambda_max, escalation, margin, iterations, waypoints,
  // speed, solver, time_limit, cancel, policy, round, iterate, scrub, compare, at_end); `env` is
  // the window's (it needs a renderer). Throws semdp::Error (bad input) on bad names and values.
  void Set(const std::string& name, const std::string& value);
  // New loop settings (a panel's edits): replans the current step with them.
  void SetLoop(const LoopSettings& loop);
  // The subgoal follows a drag on the floor (world metres); paused, it is a what-if preview.
  void BeginDrag(const Vec2& world);
  void DragTo(const Vec2& world);
  void EndDrag();
  void SetSeed(uint64_t seed);  // and a new episode
  // Another subgoal policy goes on from the current state. A baseline's checkpoint (sac,
  // sac-lagrangian) drives the env on raw actions instead, with no planner; another baseline
  // goes on too, but switching between a baseline and the loop starts the episode again
  // (their states differ).
  void SwitchPolicy(const std::string& name);
  void ScrubTo(int step);  // show (and continue from) a recorded step; pauses
  void ResetEpisode();
  void CompareSolvers();
  void ClearComparison() { compare_ = {}; }
  void CancelPlan();  // drops the pending plan and pauses

  // ---- another environment: built complete, then swapped in ----
  struct PreparedEnv {
    std::unique_ptr<Env> env;
    std::string policy_name;
    std::unique_ptr<EpisodeDriver> driver;  // on env (last: destroyed first)
  };
  // Throws semdp::Error and changes nothing when `name` cannot be built.
  PreparedEnv PrepareEnv(const std::string& name) const;
  void AdoptEnv(PreparedEnv prepared);

  // ---- frame ----
  // Installs a finished plan and, with `advance`, steps the simulation when running (a script
  // holds it back while its next event waits for a plan).
  void Update(bool advance = true);

  // ---- reading ----
  const Env& env() const { return *env_; }
  // What drives the episode (the loop or a baseline), with its history and timeline.
  const EpisodeDriver& driver() const { return *driver_; }
  // The loop; null while a baseline drives the env on raw actions.
  const SemdpRunner* runner() const { return driver_->loop(); }
  // The loop's settings; they stay while a baseline drives (for the next SE-MDP policy).
  const LoopSettings& loop() const { return loop_; }
  const EpisodeHistory& history() const { return driver_->history(); }
  const SolverComparison& comparison() const { return compare_; }
  const SubgoalDrag& drag() const { return drag_; }
  bool paused() const { return paused_; }
  AtEpisodeEnd at_end() const { return at_end_; }
  void set_at_end(AtEpisodeEnd at_end) { at_end_ = at_end; }
  // Whether and why the shown episode ended (kNotEnded while it runs, and at a step scrubbed
  // back to).
  EpisodeEnd episode_end() const { return EpisodeEndOf(driver_->last_result()); }
  bool previewing() const { return drag_.preview; }
  // A plan is being made on a worker thread (the scene shows the last finished one).
  bool planning() const { return pending_id_ != 0 || compare_.waiting > 0; }
  bool plan_pending() const { return pending_id_ != 0; }
  double planning_ms() const;  // how long the pending plan has run
  int speed() const { return speed_; }
  uint64_t seed() const { return seed_; }
  const std::string& policy_name() const { return policy_name_; }
  const std::string& error() const { return error_; }
  void clear_error() { error_.clear(); }
  void set_error(const std::string& e) { error_ = e; }
  std::optional<Vec2> mouse_target() const;
  int selected_round() const { return sel_round_; }
  int selected_iterate() const { return sel_iter_; }
  void Select(int round, int iterate) { sel_round_ = round, sel_iter_ = iterate; }
  // mouse | scripted | random, the shipped policies for this environment, the given checkpoint.
  const std::vector<std::string>& policy_choices() const { return policy_choices_; }
  // The choices as the panel shows them: a checkpoint by its file name.
  const std::vector<std::string>& policy_labels() const { return policy_labels_; }
  // One line of the --log (the window adds frame, frame_ms and the view rectangle).
  Json FrameLog() const;

 private:
  class MousePolicy;
  void SetSubgoal(const Vec2& world);
  void RequestPlan(bool new_high_step, bool record = true);
  void PollPlan();
  void PollComparison();
  void DropPlan();
  void StepOnce();
  void AdoptPolicyName(const std::string& name);
  // The loop on `env` with the mouse as its subgoal policy.
  std::unique_ptr<EpisodeDriver> MakeMouseDriver(Env* env, const LoopSettings& loop) const;

  std::unique_ptr<Env> env_;
  std::unique_ptr<MousePolicy> mouse_policy_;
  std::unique_ptr<EpisodeDriver> driver_;  // on env_, maybe with mouse_policy_ (after them)
  LoopSettings loop_;
  bool follower_pinned_ = false;  // SessionConfig::follower_pinned, or set by a panel edit
  std::string policy_name_;
  std::string checkpoint_;                     // a trained policy given by path
  std::vector<std::string> policy_choices_;    // updated by AdoptPolicyName
  std::vector<std::string> policy_labels_;     // one per choice
  std::vector<std::string> shipped_policies_;  // assets/policies/*.bin
  SubgoalDrag drag_;
  bool paused_ = false;
  AtEpisodeEnd at_end_ = AtEpisodeEnd::kPauseIfEarly;
  bool paused_at_end_ = false;  // this episode's end paused the run; going on starts the next
  int speed_ = 1;               // env steps per frame
  uint64_t seed_ = 0;
  int sel_round_ = -1, sel_iter_ = -1;
  std::string error_;
  SolverComparison compare_;
  PlanWorker compare_lm_, compare_ipopt_;  // the two backends side by side
  PlanWorker worker_;
  long long pending_id_ = 0;  // the request whose plan is awaited; 0: none
  bool pending_new_high_ = false;
  bool pending_record_ = false;
  double pending_since_s_ = 0;
  int queued_steps_ = 0;  // single steps asked for while a plan was pending
};

}  // namespace semdp::ui
