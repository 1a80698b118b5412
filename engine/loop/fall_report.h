// When and how a robot falls in the SE-MDP loop, read off a `semdp record` sidecar (one JSON line
// per env step, engine/loop/frame_record.h). An Ant episode ends when its torso drops below
// kAntFlipHeightM; that happens two ways: it tips over (ends upside down), or it sinks while
// upright (a hop's landing, legs splayed). The report also says what the loop was doing when the
// fall began, so a fall rate can be compared between states rather than guessed from a video.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace semdp {

// What the loop was doing at an env step.
enum class LoopActivity {
  kWalking,  // the tracking point is on the plan, ahead of the robot
  kPlanEnd,  // the tracking point is the plan's last waypoint (robot within d_min of its end)
  kParked,   // ... and the subgoal has stayed put (within kParkedSubgoalMoveM) for
             // kParkedSteps env steps: the robot waits at a plan end that does not move on
};
inline constexpr int kLoopActivities = 3;
const char* LoopActivityName(LoopActivity a);  // "walking", "plan_end", "parked"

inline constexpr double kParkedSubgoalMoveM = 0.3;
inline constexpr int kParkedSteps = 50;
inline constexpr double kTiltedUpZ = 0.8;  // up axis below this: tilted more than ~37 degrees
inline constexpr double kTippedUpZ = 0.5;  // ended with the up axis below this: tipped over
// Walking speed: the horizontal distance over the last kSpeedSteps env steps (fewer at the
// episode's start) divided by their time. Walking steps are also counted per speed band.
inline constexpr int kSpeedSteps = 5;
inline constexpr int kSpeedBands = 3;
inline constexpr double kSpeedBandTopMps[kSpeedBands - 1] = {0.3, 0.6};  // then 0.6 and faster
// The turn of a plan: the change of direction from the robot to the subgoal between one plan
// and the one before (0 for the first; a subgoal nearer than kTurnMinSubgoalM keeps the
// previous direction, having none of its own). Walking steps count under their plan's turn.
inline constexpr double kTurnMinSubgoalM = 0.25;
inline constexpr int kTurnBands = 4;
inline constexpr double kTurnBandTopDeg[kTurnBands - 1] = {15, 45, 90};  // then 90 and more

struct EpisodeFall {
  uint64_t seed = 0;
  int steps = 0;         // env steps recorded (the last frame's step)
  bool flipped = false;  // the episode ended by the flip rule
  bool tipped = false;   // flipped and ended with up axis < kTippedUpZ; flipped && !tipped: sank
  // Flipped episodes: the step where the fall began (the first of the last run of frames tilted
  // below kTiltedUpZ; a sink's last frame) and what the loop was doing then.
  int fall_start_step = 0;
  LoopActivity activity_at_fall = LoopActivity::kWalking;
  double speed_at_fall_mps = 0;  // walking speed at the step before the fall began
  double turn_at_fall_deg = 0;   // the turn of the plan the robot followed when it began
  int steps_in[kLoopActivities] = {0, 0, 0};
  double min_torso_z_m = 0;
};

struct FallReport {
  std::vector<EpisodeFall> episodes;
  int steps_in[kLoopActivities] = {0, 0, 0};
  int falls_in[kLoopActivities] = {0, 0, 0};  // by the activity where the fall began
  // Walking steps and the falls that began while walking, per speed band.
  int walking_steps_at_speed[kSpeedBands] = {0, 0, 0};
  int walking_falls_at_speed[kSpeedBands] = {0, 0, 0};
  // ... and per band of their plan's turn.
  int walking_steps_at_turn[kTurnBands] = {0, 0, 0, 0};
  int walking_falls_at_turn[kTurnBands] = {0, 0, 0, 0};
  int tips = 0, sinks = 0;
};

// Parses sidecar text (JSON lines of LoopFrameRecord). A new episode starts where the episode
// seed changes or the step does not grow. Throws semdp::Error (bad input) naming the line for a
// malformed line or a missing field (e.g. a sidecar of an environment run without the loop).
FallReport ReadFallReport(const std::string& jsonl_text);

// One CSV line per episode, with a header.
std::string FallReportCsv(const FallReport& report);
// A few lines: episodes, falls by kind, and per activity (and per walking speed and plan turn
// band) its steps, falls and falls per 1000 steps.
std::string FallReportSummary(const FallReport& report);

}  // namespace semdp
