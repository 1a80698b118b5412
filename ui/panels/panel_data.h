// What the debugger's panels draw (plain data, filled by the viewer or a headless command once
// per frame) and what a user asked for in them (requests the viewer carries out). The panels
// change nothing themselves but the overlay checkboxes and their own widget state.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/loop/episode_driver.h"
#include "engine/loop/episode_history.h"
#include "engine/loop/episode_timeline.h"
#include "engine/loop/semdp_runner.h"
#include "ui/panels/dock_layout.h"
#include "ui/render/overlay_data.h"
#include "ui/render/overlay_set.h"

namespace semdp::ui {

struct PanelData {
  // The scene's record of this frame: env, policy, follower, step, reward, cost.
  const OverlayData* frame = nullptr;
  // A baseline's method (sac, sac-lagrangian) when its actor drives the env on raw actions:
  // no planner or follower to show or set. Empty: the SE-MDP loop.
  std::string raw_actions_method;
  const EpisodeHistory* history = nullptr;
  LoopSettings settings;
  Robot robot = Robot::kPoint;  // which follower gains apply
  std::string follower_name;
  // The last finished plan and its problem (null: none yet).
  const PlanResult* plan = nullptr;
  const PlanProblem* problem = nullptr;
  int plans = 0;
  // Run state. Headless frames are not interactive: the controls show their values only.
  bool interactive = false;
  bool paused = false, previewing = false, planning = false;
  double planning_ms = 0, frames_per_s = 0;
  int speed = 1;
  uint64_t seed = 0;
  // What a running viewer does at an episode's end (whether and why it ended: frame).
  AtEpisodeEnd at_end = AtEpisodeEnd::kPauseIfEarly;
  // The subgoal sources to pick from and their labels (a checkpoint's file name); kept by the
  // caller. Empty: the panel shows policy_name only.
  std::span<const std::string> policy_choices, policy_labels;
  std::string policy_name, error;
  // The lambda round and iterate picked (-1: none).
  int selected_round = -1, selected_iterate = -1;
  // The episode timeline: env steps recorded, the current one, its bookmarks (null: none).
  int timeline_steps = 0, current_step = 0;
  const TimelineMarks* marks = nullptr;
  // The solver comparison (null: none made).
  const PlanResult* compare_lm = nullptr;
  const PlanResult* compare_ipopt = nullptr;
  bool comparing = false;
};

// Set by the panels when a user clicks; the viewer acts on them after the frame.
struct PanelRequests {
  bool toggle_pause = false, step_env = false, step_high = false, reset = false;
  bool compare = false, clear_compare = false, cancel_plan = false;
  std::optional<int> scrub_to, speed;
  std::optional<uint64_t> seed;
  std::optional<AtEpisodeEnd> at_end;
  std::optional<std::string> env, policy;
  std::optional<LoopSettings> settings;      // the edited settings, when any slider moved
  std::optional<std::array<int, 2>> select;  // round, iterate
  // A (waypoint, obstacle point) pair under the pointer in the constraint matrix.
  int hover_waypoint = -1, hover_obstacle = -1;
};

// The panels' own state: the columns' sizes and the text being typed. Kept by the caller.
struct PanelState {
  DockState dock;
  std::array<char, 32> env_field{};
  std::array<char, 256> follower_field{};
  bool help = false;
};

// The fields the driver alone gives (the episode so far; for the loop its plan, problem and
// settings; for a baseline its method, no plan and no follower); the rest are defaults.
// `driver` and `frame` must outlive the returned record.
PanelData PanelDataFrom(const EpisodeDriver& driver, const OverlayData& frame);

}  // namespace semdp::ui
