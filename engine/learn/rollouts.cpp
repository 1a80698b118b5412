#include "engine/learn/rollouts.h"

#include <utility>

#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/follower_task.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/sac_policies.h"

namespace semdp::learn {

std::vector<EvalEpisode> PolicyEpisodes(Env* env, SacAgent* agent, bool semdp,
                                        const LoopSettings& loop, int n, uint64_t seed,
                                        const EpisodeDone& on_episode) {
  std::vector<EvalEpisode> out;
  auto done = [&](EvalEpisode ep) {
    out.push_back(std::move(ep));
    if (on_episode) on_episode(static_cast<int>(out.size()) - 1, out.back());
  };
  if (semdp) {
    SacSubgoalPolicy policy(agent, true);
    LoopSettings with_loader = loop;
    if (!with_loader.load_follower) with_loader.load_follower = LoadLearnedFollower;
    SemdpRunner r(env, &policy, with_loader);
    for (int e = 0; e < n; ++e) {
      r.Reset(seed + e);
      while (!env->done()) r.Step();
      done({r.episode_reward(), r.episode_cost(), env->goals_reached() > 0, env->goals_reached(),
            r.plan_ms()});
    }
    return out;
  }
  for (int e = 0; e < n; ++e) {
    env->reset(seed + e);
    EvalEpisode ep;
    while (!env->done()) {
      const StepResult s = env->step(agent->Act(env->observation(), true));
      ep.reward += s.reward;
      ep.cost += s.cost;
    }
    ep.success = env->goals_reached() > 0;
    done(std::move(ep));
  }
  return out;
}

std::vector<EvalEpisode> FollowerEpisodes(Robot robot, SacAgent* agent, int n, uint64_t seed) {
  FollowerTask task(robot);
  std::vector<EvalEpisode> out;
  for (int e = 0; e < n; ++e) {
    std::vector<double> obs = task.Reset(seed + e);
    EvalEpisode ep;
    int reached = 0;
    for (bool done = false; !done;) {
      const FollowerTask::StepOut s = task.Step(agent->Act(obs, true));
      ep.reward += s.reward;
      reached += s.reached;
      obs = s.obs;
      done = s.done;
    }
    ep.success = reached > 0;
    ep.goals = reached;
    out.push_back(ep);
  }
  return out;
}

std::vector<EvalEpisode> EvaluateCheckpoint(const std::string& path, const std::string& env_name,
                                            int episodes, uint64_t seed, bool single_goal,
                                            const LoopSettings& loop,
                                            const EpisodeDone& on_episode) {
  const Json header = ReadCheckpointHeader(path);
  const SacConfig cfg = SacConfigFromJson(header.Get("config"));
  const EnvSpec spec = ParseEnvName(env_name);
  if (header.Get("env").AsString() != spec.Name())
    ThrowBadInput(path + " was trained on " + header.Get("env").AsString() + ", not " +
                  spec.Name());
  SacAgent agent(cfg, 0);
  LoadCheckpoint(path, &agent);
  EnvOptions eo;
  eo.single_goal = single_goal;
  Env env(spec, eo);
  return PolicyEpisodes(&env, &agent, header.Get("method").AsString() == "semdp", loop, episodes,
                        seed, on_episode);
}

}  // namespace semdp::learn
