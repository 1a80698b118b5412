// `semdp eval`: run the SE-MDP loop for whole episodes and report reward, cost, success and
// planner time (reference section 6 metrics).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/cli/cli.h"
#include "app/cli/plan_options.h"
#include "app/commands.h"
#include "engine/core/clock.h"
#include "engine/core/files.h"
#include "engine/core/json.h"
#include "engine/core/line_plot.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/trainer.h"
#include "engine/loop/semdp_runner.h"

namespace semdp::app {
namespace {

using learn::MeanStd;

// What the episodes were run with, for the JSON results (enough to run them again); a sweep's
// eps' are in its rows.
Json RunSettingsJson(const cli::Command& cmd, const LoopSettings& c, bool with_eps = true) {
  const PlannerSettings& p = c.planner;
  Json j = Json::Object();
  j.Set("seed", cmd.GetInt64("seed", 0))
      .Set("single_goal", cmd.Has("single-goal"))
      .Set("solver", SolverName(c.solver));
  if (with_eps) j.Set("eps_m", c.eps_m);
  return j.Set("obstacles", ObstacleSourceName(c.obstacles))
      .Set("adaptive_lambda", p.adaptive_lambda)
      .Set("lambda0", p.lambda0)
      .Set("lambda_max", p.lambda_max)
      .Set("escalation", p.escalation)
      .Set("margin_m", p.hinge_margin_m)
      .Set("iterations", p.max_iterations)
      .Set("init", InitModeName(p.init))
      .Set("waypoints", c.waypoints)
      .Set("d_min_m", c.tracking_min_dist_m);
}

// Episodes as `eval` counts them (in episode order).
struct EvalStats {
  std::vector<double> rewards, costs, plan_ms, steps;
  int successes = 0, flipped = 0;
};

// What a set of episodes is reported as, computed once for the text, the JSON and a sweep row.
struct EvalSummary {
  double reward_mean = 0, reward_std = 0, reward_se = 0;
  double cost_mean = 0, cost_std = 0, cost_se = 0;
  double success_rate = 0, steps_mean = 0;
  int flipped = 0;
};

EvalSummary Summarize(const EvalStats& st) {
  EvalSummary s;
  MeanStd(st.rewards, &s.reward_mean, &s.reward_std);
  MeanStd(st.costs, &s.cost_mean, &s.cost_std);
  s.reward_se = learn::StandardError(st.rewards);
  s.cost_se = learn::StandardError(st.costs);
  s.success_rate = static_cast<double>(st.successes) / st.rewards.size();
  for (double n : st.steps) s.steps_mean += n / st.steps.size();
  s.flipped = st.flipped;
  return s;
}

// The summary's fields, in the order both the single evaluation and a sweep row print them.
void SetSummary(const EvalSummary& s, Json* j) {
  j->Set("reward_mean", s.reward_mean)
      .Set("reward_std", s.reward_std)
      .Set("reward_se", s.reward_se)
      .Set("cost_mean", s.cost_mean)
      .Set("cost_std", s.cost_std)
      .Set("cost_se", s.cost_se)
      .Set("success_rate", s.success_rate)
      .Set("steps_mean", s.steps_mean)
      .Set("flipped_episodes", s.flipped);
}

// --eps-sweep: the same episodes at each eps' (the paper's Fig. 7 trade-off), a table on
// stdout (or JSON), DIR/eps_sweep.csv and DIR/eps_sweep.png (reward against cost with eps'
// labels, then reward and cost against eps').
template <typename Evaluate>
int EpsSweep(const cli::Command& cmd, const EnvSpec& spec, const std::string& policy,
             LoopSettings choice, const std::vector<double>& sweep, Evaluate evaluate) {
  const std::string dir = cmd.Get("out");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    ThrowBadInput("--out: cannot make directory '" + dir + "'");
  std::ostringstream csv;
  csv << "eps_m,episodes,reward_mean,reward_std,cost_mean,cost_std,success_rate\n";
  PlotSeries reward, cost;
  reward.label = "reward (mean per episode)";
  cost.label = "cost (mean per episode)";
  cost.rgb[0] = 200, cost.rgb[1] = 60, cost.rgb[2] = 40;
  Json rows = Json::Array();
  for (double eps : sweep) {
    choice.eps_m = eps;
    const EvalStats st = evaluate(choice);
    const EvalSummary sum = Summarize(st);
    char line[256];
    std::snprintf(line, sizeof line, "%.3f,%zu,%.6f,%.6f,%.6f,%.6f,%.4f\n", eps, st.rewards.size(),
                  sum.reward_mean, sum.reward_std, sum.cost_mean, sum.cost_std, sum.success_rate);
    csv << line;
    reward.x.push_back(eps), reward.y.push_back(sum.reward_mean);
    cost.x.push_back(eps), cost.y.push_back(sum.cost_mean);
    Json row = Json::Object();
    row.Set("eps_m", eps);
    SetSummary(sum, &row);
    rows.Push(row);
    if (!cmd.Has("json")) {
      std::printf("eps' %g m  reward %.3f +- %.3f  cost %.2f +- %.2f  success %.0f%%", eps,
                  sum.reward_mean, sum.reward_std, sum.cost_mean, sum.cost_std,
                  100 * sum.success_rate);
      if (spec.robot == Robot::kAnt) std::printf("  ended by a flip %d", sum.flipped);
      std::printf("\n");
    }
  }
  WriteFileAtomic(dir + "/eps_sweep.csv", csv.str());
  // As the paper's Fig. 7: reward against cost, each point labelled with its eps'; then each
  // against eps'.
  PlotSeries trade;
  trade.label = spec.Name() + ", " + std::filesystem::path(policy).filename().string() +
                " at the eps' (m) beside each point";
  trade.line = false;
  trade.dots = true;
  trade.x = cost.y;
  trade.y = reward.y;
  for (double eps : sweep) {
    char t[16];
    std::snprintf(t, sizeof t, "%g", eps);
    trade.point_labels.push_back(t);
  }
  reward.dots = cost.dots = true;
  PlotPanel tp, rp, cp;
  tp.title = "reward against cost";
  tp.x_label = "cost (mean per episode)";
  tp.series = {trade};
  rp.title = "reward against eps'";
  rp.x_label = "eps' (m)";
  rp.series = {reward};
  cp.title = "cost against eps'";
  cp.x_label = "eps' (m)";
  cp.series = {cost};
  WritePlotPng(dir + "/eps_sweep.png", {tp, rp, cp});
  if (cmd.Has("json")) {
    std::printf("%s\n", Json::Object()
                            .Set("env", spec.Name())
                            .Set("policy", policy)
                            .Set("settings", RunSettingsJson(cmd, choice, false))
                            .Set("sweep", rows)
                            .Dump()
                            .c_str());
  } else {
    std::printf("wrote %s/eps_sweep.csv and %s/eps_sweep.png\n", dir.c_str(), dir.c_str());
  }
  return 0;
}

}  // namespace

int RunEval(const Args& args) {
  std::vector<cli::Option> options = {
      {"policy", "NAME|PATH", "scripted | random | a checkpoint from semdp train", "scripted"},
      {"episodes", "N", "episodes (1..100000)", "10"},
      {"seed", "S", "seed of the first episode (episode i uses S+i)", "0"},
      {"single-goal", "", "end each episode at its first success (success rate)", ""},
      {"eps-sweep", "LIST",
       "evaluate at each eps' of a comma-separated list (the paper's Fig. 7: 0.3,0.4,0.5,0.6,0.7) "
       "and write DIR/eps_sweep.csv and DIR/eps_sweep.png",
       ""},
      {"out", "DIR", "where --eps-sweep writes its CSV and plot", "eps-sweep"},
      {"threads", "N", "episodes on N threads (1..64), each with its own env: the same episodes",
       "1"},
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
  const int episodes = cmd.GetInt("episodes", 1, 100000);
  const uint64_t seed = static_cast<uint64_t>(cmd.GetInt64("seed", 0));
  LoopSettings choice = ParsePlannerOptions(cmd);
  ParseLoopOptions(cmd, &choice);
  EnvOptions env_options;
  env_options.single_goal = cmd.Has("single-goal");
  const std::string policy_name = cmd.Get("policy");
  const bool checkpoint = policy_name != "scripted" && policy_name != "random";
  const int threads = cmd.GetInt("threads", 1, 64);
  if (checkpoint) {
    if (!std::filesystem::exists(policy_name))
      ThrowBadInput("--policy: no such checkpoint '" + policy_name + "' (or use scripted, random)");
    NoteOtherPhysics(policy_name);
    UseCheckpointFollower(policy_name, &choice);
  }
  std::vector<double> sweep;
  if (cmd.Has("eps-sweep")) {
    sweep = cmd.GetDoubles("eps-sweep");
    for (double e : sweep)
      if (!(e > 0) || e > 5) ThrowBadInput("--eps-sweep: every eps' must be in (0, 5] m");
  }

  // Episodes seed .. seed+episodes-1 of the loop (or of a baseline checkpoint) with `c`.
  auto evaluate = [&](const LoopSettings& c) {
    EvalStats st;
    const double t0 = NowSeconds();
    auto report = [&](int e) {
      const double rate = (e + 1) / (NowSeconds() - t0);
      std::fprintf(stderr,
                   "\reval: eps' %g, episode %d/%d, reward %.2f, cost %.0f, %.2f episodes/s, "
                   "ETA %.0f s ",
                   c.eps_m, e + 1, episodes, st.rewards.back(), st.costs.back(), rate,
                   (episodes - e - 1) / rate);
    };
    // Each episode is counted and reported as it ends (a Car or Ant episode takes seconds).
    auto add = [&](int e, const learn::EvalEpisode& ep) {
      st.rewards.push_back(ep.reward);
      st.costs.push_back(ep.cost);
      st.successes += ep.success;
      st.steps.push_back(ep.steps);
      st.flipped += ep.flipped;
      st.plan_ms.insert(st.plan_ms.end(), ep.plan_ms.begin(), ep.plan_ms.end());
      report(e);
    };
    if (checkpoint) {
      // A checkpoint: the mean action; the SE-MDP with adaptive lambda, or raw actions.
      learn::EvaluateCheckpoint(policy_name, spec.Name(), episodes, seed, env_options.single_goal,
                                c, add, threads);
    } else {
      // The scripted or random policy: each thread its own env, policy and runner.
      struct Loop {
        Loop(const EnvSpec& spec, const EnvOptions& options) : env(spec, options) {}
        Env env;
        std::unique_ptr<SubgoalPolicy> policy;
        std::unique_ptr<SemdpRunner> runner;
      };
      auto make_worker = [&]() -> learn::EpisodeWorker {
        auto loop = std::make_shared<Loop>(spec, env_options);
        loop->policy = MakeSubgoalPolicy(policy_name, seed);
        loop->runner = std::make_unique<SemdpRunner>(&loop->env, loop->policy.get(), c);
        return [loop, seed](int e) {
          return learn::LoopEpisode(loop->runner.get(), loop->env, seed + static_cast<uint64_t>(e));
        };
      };
      learn::RunEpisodes(episodes, threads, make_worker, add);
    }
    std::fprintf(stderr, "\n");
    return st;
  };
  if (!sweep.empty()) return EpsSweep(cmd, spec, policy_name, choice, sweep, evaluate);

  const EvalStats st = evaluate(choice);
  const EvalSummary sum = Summarize(st);
  const double plan_med = Median(st.plan_ms);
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
    out.Set("env", spec.Name()).Set("policy", policy_name).Set("episodes", episodes);
    SetSummary(sum, &out);
    out.Set("plan_ms_median", plan_med)
        .Set("follower", follower)
        .Set("settings", RunSettingsJson(cmd, choice))
        .Set("rewards", Json(st.rewards))
        .Set("costs", Json(st.costs))
        .Set("steps", Json(st.steps));
    std::printf("%s\n", out.Dump().c_str());
  } else {
    std::printf("%s, policy %s, %d episodes (seeds %llu..%llu), solver %s, eps' %g m\n",
                spec.Name().c_str(), policy_name.c_str(), episodes,
                static_cast<unsigned long long>(seed),
                static_cast<unsigned long long>(seed + episodes - 1), SolverName(choice.solver),
                choice.eps_m);
    std::printf(
        "reward %.3f +- %.3f (standard error %.3f)   cost %.2f +- %.2f (standard error %.2f)   "
        "episodes with a success %.0f%%\n",
        sum.reward_mean, sum.reward_std, sum.reward_se, sum.cost_mean, sum.cost_std, sum.cost_se,
        100 * sum.success_rate);
    std::printf("planner: %zu plans, median %.3f ms per plan; follower %s, d_min %.2f m\n",
                st.plan_ms.size(), plan_med, follower.c_str(), choice.tracking_min_dist_m);
    // Only the Ant ends early (a flip); its episodes are then shorter and earn less.
    if (spec.robot == Robot::kAnt)
      std::printf("episodes: %.0f env steps on average, %d of %d ended early by a flip\n",
                  sum.steps_mean, sum.flipped, episodes);
  }
  return 0;
}

}  // namespace semdp::app
