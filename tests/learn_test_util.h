// Helpers shared by the learning tests (checkpoints, the trainer, the train and eval commands).
#pragma once

#include <filesystem>
#include <string>

#include "engine/learn/trainer.h"
#include "test_util.h"

namespace semdp::learn {

// testing::TempPath with nothing there yet (the trainer creates its run directory itself).
inline std::string TempDir(const std::string& name) {
  const std::string d = testing::TempPath("learn_" + name);
  std::filesystem::remove_all(d);
  return d;
}

// A short PointGoal1 SE-MDP run with small networks: checkpoints every 1000 env steps, an
// evaluation episode every `eval_every`.
inline TrainOptions ShortRun(const std::string& dir, long long steps, long long eval_every = 2000) {
  TrainOptions o;
  o.env = "PointGoal1";
  o.env_steps = steps;
  o.seed = 4;
  o.out_dir = dir;
  o.eval_every = eval_every;  // 0: no evaluation episodes
  o.eval_episodes = 1;
  o.checkpoint_every = 1000;
  o.sac.random_steps = 50;
  o.sac.batch = 32;
  o.sac.hidden = 16;
  o.sac.replay_capacity = 10000;
  return o;
}

}  // namespace semdp::learn
