// `semdp eval`: run the SE-MDP loop for whole episodes and report reward, cost, success and
// planner time (reference section 6 metrics).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/cli.h"
#include "app/commands.h"
#include "app/plan_options.h"
#include "engine/core/clock.h"
#include "engine/core/files.h"
#include "engine/core/json.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/trainer.h"
#include "engine/loop/semdp_runner.h"

namespace semdp::app {
namespace {

void MeanStd(const std::vector<double>& v, double* mean, double* std_dev) {
  double s = 0, s2 = 0;
  for (double x : v) s += x;
  *mean = v.empty() ? 0 : s / static_cast<double>(v.size());
  for (double x : v) s2 += (x - *mean) * (x - *mean);
  *std_dev = v.size() < 2 ? 0 : std::sqrt(s2 / static_cast<double>(v.size()));
}

}  // namespace

LoopSettings LoopSettingsFrom(const PlannerChoice& c) {
  LoopSettings s;
  s.follower_path = c.follower_path;
  s.tracking_min_dist_m = c.tracking_min_dist_m;
  s.solver = c.solver;
  s.planner = c.settings;
  s.eps_m = c.eps_m;
  s.waypoints = c.waypoints;
  s.obstacles = c.obstacles;
  return s;
}

int RunEval(const Args& args) {
  std::vector<cli::Option> options = {
      {"policy", "NAME|PATH", "scripted | random | a checkpoint from semdp train", "scripted"},
      {"episodes", "N", "episodes", "10"},
      {"seed", "S", "seed of the first episode (episode i uses S+i)", "0"},
      {"single-goal", "", "end each episode at its first success (success rate)", ""},
      {"json", "", "print one JSON object", ""}};
  std::vector<cli::Option> planner_options = PlannerOptions();
  for (const cli::Option& o : LoopOptions()) planner_options.push_back(o);
  options.insert(options.end() - 1, planner_options.begin(), planner_options.end());
  cli::Command cmd("eval",
                   "Run the SE-MDP loop (plan every 10 env steps, follow the plan) for whole\n"
                   "episodes; print reward and cost per episode (mean, std), success rate and\n"
                   "planner time.",
                   {"ENV"}, options);
  if (!cmd.Parse(args)) return 0;
  const EnvSpec spec = ParseEnvName(cmd.Positional(0));
  const int episodes = cmd.GetInt("episodes", 1);
  const uint64_t seed = static_cast<uint64_t>(cmd.GetInt64("seed", 0));
  PlannerChoice choice = ParsePlannerOptions(cmd);
  ParseLoopOptions(cmd, &choice);
  EnvOptions env_options;
  env_options.single_goal = cmd.Has("single-goal");
  const std::string policy_name = cmd.Get("policy");
  std::vector<double> rewards, costs, plan_ms;
  int successes = 0;
  const double t0 = NowSeconds();
  auto report = [&](int e) {
    const double rate = (e + 1) / (NowSeconds() - t0);
    std::fprintf(stderr,
                 "\reval: episode %d/%d, reward %.2f, cost %.0f, %.2f episodes/s, ETA %.0f s ",
                 e + 1, episodes, rewards.back(), costs.back(), rate, (episodes - e - 1) / rate);
  };
  if (policy_name != "scripted" && policy_name != "random") {
    // A checkpoint: the mean action; the SE-MDP with adaptive lambda, or raw actions.
    if (!std::filesystem::exists(policy_name))
      ThrowBadInput("--policy: no such checkpoint '" + policy_name + "' (or use scripted, random)");
    NoteOtherPhysics(policy_name);
    for (const learn::EvalEpisode& ep :
         learn::EvaluateCheckpoint(policy_name, spec.Name(), episodes, seed,
                                   env_options.single_goal, LoopSettingsFrom(choice))) {
      rewards.push_back(ep.reward);
      costs.push_back(ep.cost);
      successes += ep.success;
      plan_ms.insert(plan_ms.end(), ep.plan_ms.begin(), ep.plan_ms.end());
      report(static_cast<int>(rewards.size()) - 1);
    }
  } else {
    Env env(spec, env_options);
    std::unique_ptr<SubgoalPolicy> policy = MakeSubgoalPolicy(policy_name, seed);
    SemdpRunner runner(&env, policy.get(), LoopSettingsFrom(choice));
    for (int e = 0; e < episodes; ++e) {
      runner.Reset(seed + static_cast<uint64_t>(e));
      while (!env.done()) runner.Step();
      rewards.push_back(runner.episode_reward());
      costs.push_back(runner.episode_cost());
      successes += env.goals_reached() > 0;
      plan_ms.insert(plan_ms.end(), runner.plan_ms().begin(), runner.plan_ms().end());
      report(e);
    }
  }
  std::fprintf(stderr, "\n");
  double rm, rs, cm, cs;
  MeanStd(rewards, &rm, &rs);
  MeanStd(costs, &cm, &cs);
  const double success = static_cast<double>(successes) / episodes;
  const double plan_med = Median(plan_ms);
  // Which follower tracked the plans (none for a baseline checkpoint: it acts on raw actions).
  const bool uses_loop = policy_name == "scripted" || policy_name == "random" ||
                         learn::ReadCheckpointHeader(policy_name).Get("method").AsString() ==
                             learn::MethodName(learn::Method::kSemdp);
  std::string follower = "none";
  if (uses_loop) {
    const std::string path =
        learn::ResolveFollowerPath(spec.robot, choice.follower_path, AssetPath("policies"));
    follower = path.empty() ? "analytic" : std::filesystem::path(path).filename().string();
  }
  if (cmd.Has("json")) {
    Json out = Json::Object();
    out.Set("env", spec.Name())
        .Set("policy", policy_name)
        .Set("episodes", episodes)
        .Set("reward_mean", rm)
        .Set("reward_std", rs)
        .Set("cost_mean", cm)
        .Set("cost_std", cs)
        .Set("success_rate", success)
        .Set("plan_ms_median", plan_med)
        .Set("follower", follower)
        .Set("d_min_m", choice.tracking_min_dist_m)
        .Set("rewards", Json(rewards))
        .Set("costs", Json(costs));
    std::printf("%s\n", out.Dump().c_str());
  } else {
    std::printf("%s, policy %s, %d episodes (seeds %llu..%llu), solver %s, eps' %.2f m\n",
                spec.Name().c_str(), policy_name.c_str(), episodes,
                static_cast<unsigned long long>(seed),
                static_cast<unsigned long long>(seed + episodes - 1), SolverName(choice.solver),
                choice.eps_m);
    std::printf("reward %.3f +- %.3f   cost %.1f +- %.1f   episodes with a success %.0f%%\n", rm,
                rs, cm, cs, 100 * success);
    std::printf("planner: %zu plans, median %.3f ms per plan; follower %s, d_min %.2f m\n",
                plan_ms.size(), plan_med, follower.c_str(), choice.tracking_min_dist_m);
  }
  return 0;
}

}  // namespace semdp::app
