// Episodes of a trained agent with its mean action, shared by the trainer's evaluations and
// `semdp eval`: through the SE-MDP (plan, follow; the loop's settings decide lambda), on the
// raw actions (SAC baselines), or on the follower task.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/core/json.h"
#include "engine/env/env.h"
#include "engine/learn/follower_task.h"
#include "engine/learn/sac.h"
#include "engine/loop/semdp_runner.h"

namespace semdp::learn {

struct EvalEpisode {
  double reward = 0, cost = 0;
  bool success = false;
  int goals = 0;         // goals (or follower targets) reached
  int steps = 0;         // env steps the episode lasted (the time limit unless it ended early)
  bool flipped = false;  // ended early because the Ant's torso fell (StepInfo::flipped)
  std::vector<double> plan_ms;
};

// Called after each episode (index from 0) as soon as it ends (and all before it), so that long
// evaluations can show progress; the episodes are returned all the same.
using EpisodeDone = std::function<void(int index, const EvalEpisode& episode)>;

// Runs episodes 0..n-1 on `threads` threads (1: on the calling thread). `make_worker` is called
// on the calling thread once per thread and returns what runs episode i there (with its own env
// and policy: an episode must depend only on its index). `on_episode` sees the episodes in
// index order, from the calling thread; the result is in index order too. An exception from a
// worker stops the others after their episode and is rethrown here.
using EpisodeWorker = std::function<EvalEpisode(int index)>;
std::vector<EvalEpisode> RunEpisodes(int n, int threads,
                                     const std::function<EpisodeWorker()>& make_worker,
                                     const EpisodeDone& on_episode = {});

// One episode of the SE-MDP loop from reset(seed), with the runner's policy and follower.
EvalEpisode LoopEpisode(SemdpRunner* runner, const Env& env, uint64_t seed);

// Mean and population standard deviation (0 for fewer than two values), as `eval` reports them.
void MeanStd(const std::vector<double>& v, double* mean, double* std_dev);
// Standard error of the mean: the sample standard deviation (n - 1) over sqrt(n); 0 for fewer
// than two values. What a difference of two means is judged against.
double StandardError(const std::vector<double>& v);

// Episodes seed, seed+1, ... of `env`: through the SE-MDP when `semdp`, else on raw actions.
std::vector<EvalEpisode> PolicyEpisodes(Env* env, SacAgent* agent, bool semdp,
                                        const LoopSettings& loop, int n, uint64_t seed);
// Episodes of the follower task of `robot` (with `task`'s targets and penalty): reward and
// targets reached.
std::vector<EvalEpisode> FollowerEpisodes(Robot robot, SacAgent* agent, int n, uint64_t seed,
                                          const FollowerTaskOptions& task = {});

// Evaluates a checkpoint: episodes with the mean action, adaptive lambda for the SE-MDP when
// `loop` says so. Throws semdp::Error (bad input) for a checkpoint of another environment.
// `threads` > 1 runs the episodes on that many threads (RunEpisodes), each with its own env and
// copy of the agent: every episode depends only on its seed, so they are the same episodes.
std::vector<EvalEpisode> EvaluateCheckpoint(const std::string& path, const std::string& env,
                                            int episodes, uint64_t seed, bool single_goal,
                                            const LoopSettings& loop,
                                            const EpisodeDone& on_episode = {}, int threads = 1);
// The same with the checkpoint's header already read (ReadCheckpointHeader(path)).
std::vector<EvalEpisode> EvaluateCheckpoint(const std::string& path, const Json& header,
                                            const std::string& env, int episodes, uint64_t seed,
                                            bool single_goal, const LoopSettings& loop,
                                            const EpisodeDone& on_episode = {}, int threads = 1);

}  // namespace semdp::learn
