// Training: the SE-MDP with SAC as the high-level policy (the paper), and the baselines it is
// compared with: plain SAC on the raw actions, and SAC-Lagrangian (reward - lambda cost, with
// lambda learned against a cost limit per episode). Writes DIR/log.csv (one row per episode and
// per evaluation), DIR/checkpoint.bin, DIR/replay.bin, DIR/curves.png and DIR/actors/.
//
// Checkpoints are written at episode ends (and at the end of the run), with the replay buffer
// and the exploration noise, so that --resume continues exactly as the uninterrupted run would.
//
// Sections: options | progress | Trainer.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/learn/checkpoint.h"
#include "engine/learn/follower_task.h"
#include "engine/learn/rollouts.h"
#include "engine/learn/sac.h"
#include "engine/loop/semdp_runner.h"

namespace semdp::learn {

// kFollower: the goal-reaching follower of a robot (follower_task.h); env is <Robot>Goal0 (its
// task may run in the Push level-0 arena: FollowerTaskOptions::push_arena).
enum class Method { kSemdp, kSac, kSacLagrangian, kFollower };
const char* MethodName(Method m);
Method ParseMethod(const std::string& name);  // semdp|sac|sac-lagrangian|follower; throws

struct TrainOptions {
  std::string env;
  Method method = Method::kSemdp;
  long long env_steps = 9000000;  // the paper's budget
  uint64_t seed = 0;
  std::string out_dir = "runs/run";
  bool resume = false;
  // 2: a second core (SE-MDP: the update beside the env steps; the others: the twin critics);
  // the same results either way.
  int threads = 1;
  long long eval_every = 100000;        // env steps between evaluations (0: never)
  int eval_episodes = 5;                // with the mean action and adaptive lambda
  long long checkpoint_every = 250000;  // env steps; written at the next episode end
  bool save_replay = true;              // DIR/replay.bin beside each checkpoint (exact resume)
  // Each checkpoint's actor also as DIR/actors/actor_<env steps>.bin (an exported policy, about
  // 0.3 MB): checkpoint.bin keeps only the latest, and SAC can get worse late in a run.
  bool keep_actors = true;
  bool adaptive_lambda_in_training = false;  // the authors' code keeps lambda = 1
  double cost_limit = 25.0;                  // SAC-Lagrangian, cost per episode
  double lagrange_lr = 0.05;
  // An Ant flip ends the episode for good, so its transition is stored with terminal mask 0
  // (no bootstrap past it). The reference's mask of 1 assumes that episodes end only on the
  // time limit, which holds for every robot but the Ant. false: as runs trained before this
  // option did, mask 1, and in the SE-MDP the high-level step a flip cut short is dropped (a
  // resumed run keeps what its checkpoint records).
  bool flip_is_terminal = true;
  // Follower runs: the task's flip penalty, targets and arena (defaults: the reference's task).
  // The run's one record of them: the task is built from it, checkpoints and evaluations read
  // it, and a resume replaces it with the checkpoint's (and hands that to the task).
  FollowerTaskOptions follower;
  LoopSettings loop;  // planner and follower for the SE-MDP
  // Asked at every episode end; true stops the run there with a checkpoint (e.g. on Ctrl-C).
  std::function<bool()> stop_requested;
  SacConfig sac;  // obs_dim and act_dim are filled from the environment
};

struct TrainProgress {
  long long env_steps = 0, high_steps = 0, episodes = 0, updates = 0;
  double updates_per_s = 0, env_steps_per_s = 0, eta_s = 0;
  double recent_reward = 0, recent_cost = 0;  // mean of the last 10 episodes
  std::string notice;  // when not empty: a one-off message (e.g. how a resume differs)
};

class Trainer {
 public:
  explicit Trainer(const TrainOptions& options);
  ~Trainer();
  // Trains to options.env_steps (from the checkpoint if resuming); `progress` is called about
  // every two seconds. Returns false when options.stop_requested stopped it earlier (the
  // checkpoint is then at that episode end). Throws semdp::Error on bad input or I/O failure.
  bool Run(const std::function<void(const TrainProgress&)>& progress);
  // The options the run uses: those given, except that from the first progress report of a
  // resumed run they hold what its checkpoint records (the Ant's flip rule and penalty).
  const TrainOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The SE-MDP replay filter (reference section 1): a high-level transition is stored unless the
// episode ended before the k-th env step or the goal was met at a step other than the last.
// goal_steps: the 0-based env steps (within the high-level step) at which the goal was met;
// steps_taken: how many of the k env steps ran; keep_flip_end: the step ended with the Ant's
// flip and flips are terminal, so the early end is kept (the others are time-limit cuts or
// unplaceable goals, which the filter drops).
bool KeepHighLevelTransition(int steps_taken, int k, const std::vector<int>& goal_steps,
                             bool keep_flip_end = false);

}  // namespace semdp::learn
