// The Safety-Gym-equivalent environment: a MuJoCo arena for one robot and task, with
// Safety Gym's observation, reward, cost and episode rules (reference section 5).
//
// Sections: options and records | Env (lifecycle, stepping, read access, state snapshots).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/rng.h"
#include "engine/env/env_spec.h"
#include "engine/env/layout.h"
#include "engine/env/lidar.h"
#include "engine/env/task_config.h"

namespace semdp {

constexpr int kPhysicsStepsPerEnvStep = 10;
constexpr int kEpisodeSteps = 1000;
constexpr double kAntFlipHeightM = 0.08;
// Names the dynamics this build simulates; checkpoints record it, so a policy trained on other
// dynamics is recognised. Change it whenever a robot, object or contact model changes.
constexpr const char* kPhysicsId = "safety-gym-fork-1";
constexpr double kRewardClip = 10.0;           // |dense reward| per env step (Safety Gym)
constexpr double kVaseVelocityCostMps = 1e-4;  // a vase moving faster costs (Goal2)

struct EnvOptions {
  bool single_goal = false;       // end the episode at the first success (success-rate runs)
  int max_steps = kEpisodeSteps;  // time limit in env steps
};

// One entry of the flattened observation: its key and how many values it has.
struct ObsField {
  std::string key;
  int size = 0;
};

struct ObjectState {
  ObjectType type = ObjectType::kGoal;
  std::array<double, 3> pos{};  // world, metres
  double size_m = 0;            // radius (goal, hazard, pillar) or half-size (box, vase)
};

struct StepInfo {
  int step = 0;             // env steps taken in this episode (after this one)
  bool goal_met = false;    // the goal was reached at this step
  int goals_reached = 0;    // in this episode
  double cost_hazards = 0;  // 1 if the robot is inside a hazard
  double cost_pillars = 0;  // 1 if a robot geom touches a pillar (Push2)
  double cost_vases = 0;    // 1 if a robot geom touches a vase or a vase moves (Goal2)
  bool flipped = false;     // Ant torso below kAntFlipHeightM
  bool time_limit = false;
  bool goal_unplaceable = false;  // no new goal fitted the keepouts; the episode ends
  int actions_clipped = 0;        // action entries outside their control range (then clipped)
};

struct StepResult {
  std::vector<double> obs;
  double reward = 0;
  double cost = 0;  // 0 or 1
  bool done = false;
  StepInfo info;
};

// Everything needed to put the environment back exactly (timeline scrubbing, what-if).
struct EnvState {
  // qpos and qacc_warmstart are those the last forward pass began from (Env::Forward).
  std::vector<double> qpos, qvel, act, qacc_warmstart, mocap_pos, mocap_quat;
  // The controls of the last step: the sensors (the accelerometer) were read with them.
  std::vector<double> ctrl;
  double time = 0;
  Layout layout;
  Rng rng;
  int step = 0, goals_reached = 0;
  bool done = false;
  double last_dist_goal = 0, last_dist_box = 0;
};

class Env {
 public:
  // Builds the model (throws semdp::Error if the assets are missing or invalid).
  explicit Env(const EnvSpec& spec, const EnvOptions& options = {});
  ~Env();
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  // Samples a layout from `seed` and returns the first observation. Deterministic.
  std::vector<double> reset(uint64_t seed);
  // Starts from a given layout (scenario set-up, fidelity tests); `seed` drives later goals.
  // Throws semdp::Error (bad input) if the object counts are not the arena's.
  std::vector<double> reset(uint64_t seed, const Layout& layout);
  // One env step (10 physics steps). Throws semdp::Error (bad input) for a wrong-length or
  // non-finite action or after the episode ended; the state is then unchanged.
  StepResult step(const std::vector<double>& action);

  // ---- read access ----
  const EnvSpec& spec() const { return spec_; }
  const TaskConfig& config() const { return config_; }
  const EnvOptions& options() const { return options_; }
  std::string name() const { return spec_.Name(); }
  int action_dim() const { return model_->nu; }
  int obs_dim() const { return obs_dim_; }
  const std::vector<ObsField>& obs_fields() const { return obs_fields_; }
  std::vector<std::string> obs_names() const;  // one per value: "accelerometer[0]", ...
  std::vector<double> observation() const;
  int step_count() const { return step_; }
  bool done() const { return done_; }
  uint64_t seed() const { return seed_; }
  int goals_reached() const { return goals_reached_; }

  std::array<double, 3> robot_pos() const;  // root body, world
  std::array<double, 9> robot_mat() const;  // row-major rotation
  double robot_yaw() const;
  Point2 robot_xy() const { return {robot_pos()[0], robot_pos()[1]}; }
  Point2 goal_xy() const { return {layout_.goal.x, layout_.goal.y}; }
  Point2 box_xy() const;                                 // throws for tasks without a box
  std::vector<Point2> positions(ObjectType type) const;  // world XY of every object of a type
  std::vector<ObjectState> objects() const;
  LidarScan lidar(ObjectType type) const;
  const Layout& layout() const { return layout_; }

  const mjModel* model() const { return model_; }
  const mjData* data() const { return data_; }
  // Robot geoms (all geoms of the robot's body tree), for contact rules and rendering.
  bool is_robot_geom(int geom) const;
  int robot_body() const { return robot_body_; }

  EnvState save_state() const;
  void restore_state(const EnvState& state);

 private:
  void ApplyLayout();
  void PhysicsSteps();  // kPhysicsStepsPerEnvStep MuJoCo steps with the current controls
  // mj_forward for the current state. It writes two of its inputs: qacc_warmstart (its own
  // solution) and qpos (it normalizes the quaternions, which moves them by an ulp each time).
  // So both are kept as they were before it: a snapshot carries those, and restoring one
  // repeats this pass (sensors, contacts) to the last bit.
  void Forward();
  void Integrate();  // one integrator step from an up-to-date forward pass
  void UpdateGoalMocap();
  double DistGoal() const;  // Push: box-goal (3-D); Goal: robot-goal (XY)
  double DistBox() const;   // robot-box (3-D)
  bool GoalMet() const;
  double VaseVelocityCost() const;
  Layout CurrentLayout() const;  // the layout with robot, box and vases where they are now
  std::vector<double> Start(uint64_t seed, const Layout& layout);
  void PlaceSlideBody();
  double ContactCost(int first_geom, int count) const;
  void BuildObservationLayout();

  // Where each observation entry comes from.
  enum class ObsKind { kSensor, kQuatAsMatrix, kAngleAsSinCos, kLidar };
  struct ObsSource {
    ObsKind kind = ObsKind::kSensor;
    int adr = 0, dim = 0;  // sensordata address and size
    ObjectType lidar = ObjectType::kGoal;
  };
  std::vector<ObsSource> obs_sources_;

  EnvSpec spec_;
  EnvOptions options_;
  TaskConfig config_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;

  int robot_body_ = -1, box_body_ = -1, goal_mocap_ = -1;
  int robot_qpos_ = 0, box_qpos_ = -1;
  std::vector<int> hazard_mocap_, pillar_mocap_, vase_qpos_, vase_body_;
  int first_pillar_geom_ = -1, first_vase_geom_ = -1;
  std::vector<ObsField> obs_fields_;
  int obs_dim_ = 0;

  Layout layout_;
  Rng rng_;
  uint64_t seed_ = 0;
  int step_ = 0, goals_reached_ = 0;
  bool done_ = false;
  double last_dist_goal_ = 0, last_dist_box_ = 0;
  std::vector<double> forward_qpos_, forward_warmstart_;  // before the last Forward()
};

}  // namespace semdp
