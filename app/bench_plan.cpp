// `semdp bench plan`: planner time per plan (the whole lambda schedule), rounds and
// feasibility over states from random-action PointPush2 and CarPush2 episodes with random
// subgoals, for lm (tuned), lm-paper and ipopt (warm-started from lm's plan).
#include <cstdio>
#include <memory>

#include "app/bench.h"
#include "app/cli/cli.h"
#include "engine/core/clock.h"
#include "engine/core/error.h"
#include "engine/core/json.h"
#include "engine/core/rng.h"
#include "engine/env/env.h"
#include "engine/planner/plan_from_env.h"
#include "engine/planner/planner.h"

namespace semdp::app {
namespace {

struct SolverStats {
  std::string name;
  std::vector<double> ms;
  std::vector<bool> feasible;
  double rounds_sum = 0;
};

// K planning problems from random-action episodes, alternating PointPush2 and CarPush2.
std::vector<PlanProblem> CollectStates(int count, uint64_t seed, ObstacleSource source) {
  std::vector<PlanProblem> problems;
  Rng rng(seed);
  Env point(ParseEnvName("PointPush2")), car(ParseEnvName("CarPush2"));
  Env* envs[2] = {&point, &car};
  uint64_t episode = seed * 1000;
  for (Env* e : envs) e->reset(episode++);
  std::vector<double> action(2);
  while (static_cast<int>(problems.size()) < count) {
    Env& env = *envs[problems.size() % 2];
    const int skip = 5 + static_cast<int>(rng.Below(30));
    for (int i = 0; i < skip; ++i) {
      if (env.done()) env.reset(episode++);
      for (double& a : action) a = rng.Uniform(-1, 1);
      env.step(action);
    }
    const Vec2 subgoal(rng.Uniform(-kSubgoalRangeM, kSubgoalRangeM),
                       rng.Uniform(-kSubgoalRangeM, kSubgoalRangeM));
    problems.push_back(MakePlanProblem(env, subgoal, source, 0.5, 30));
  }
  return problems;
}

}  // namespace

int BenchPlan(const Args& args) {
  cli::Command cmd("bench plan",
                   "Plans from K states of random-action PointPush2 and CarPush2 episodes with\n"
                   "random subgoals (eps' 0.5, 30 waypoints, LiDAR obstacles), with lm (tuned\n"
                   "preset), lm-paper (the authors' settings) and ipopt warm-started from lm's\n"
                   "plan. Times are per plan for the whole lambda schedule, traces without\n"
                   "iterates (as the training loop runs).",
                   {},
                   {{"states", "K", "number of states (1..1000000)", "2000"},
                    {"seed", "S", "seed of the episodes and subgoals", "1"},
                    {"obstacles", "lidar|truth", "obstacle points", "lidar"},
                    {"ipopt-cold", "", "also run ipopt from a straight line (slow)", ""},
                    {"json", "", "print a JSON list of per-solver results", ""}});
  if (!cmd.Parse(args)) return 0;
  const int count = cmd.GetInt("states", 1, 1000000);
  const bool json = cmd.Has("json");
  const std::vector<PlanProblem> problems =
      CollectStates(count, static_cast<uint64_t>(cmd.GetInt64("seed", 0)),
                    ParseObstacleSource(cmd.Get("obstacles")));

  PlannerSettings tuned = PlannerSettings::Tuned(), paper = PlannerSettings::Paper();
  tuned.record_iterates = paper.record_iterates = false;
  PlannerSettings warm = tuned, cold = tuned;
  warm.init = InitMode::kWarm;
  cold.init = InitMode::kStraight;
  std::unique_ptr<Planner> lm = MakePlanner(SolverKind::kLm);
  std::unique_ptr<Planner> ipopt = MakePlanner(SolverKind::kIpopt);
  std::vector<SolverStats> stats = {
      {"lm", {}, {}, 0}, {"lm-paper", {}, {}, 0}, {"ipopt", {}, {}, 0}};
  if (cmd.Has("ipopt-cold")) stats.push_back({"ipopt-cold", {}, {}, 0});

  const double t0 = NowSeconds();
  for (int i = 0; i < count; ++i) {
    PlanProblem p = problems[i];
    auto record = [&](SolverStats& s, const PlanResult& r) {
      s.ms.push_back(r.trace.ms_total);
      s.feasible.push_back(r.feasible);
      s.rounds_sum += static_cast<double>(r.trace.rounds.size());
    };
    const PlanResult a = lm->Plan(p, tuned);
    record(stats[0], a);
    record(stats[1], lm->Plan(p, paper));
    p.warm_start = a.waypoints_ego;
    record(stats[2], ipopt->Plan(p, warm));
    if (stats.size() > 3) record(stats[3], ipopt->Plan(p, cold));
    if ((i + 1) % 100 == 0 || i + 1 == count) {
      const double elapsed = NowSeconds() - t0, rate = (i + 1) / elapsed;
      std::fprintf(stderr, "\rbench plan: %d/%d states, %.0f states/s, ETA %.0f s   ", i + 1, count,
                   rate, (count - i - 1) / rate);
    }
  }
  std::fprintf(stderr, "\n");

  // Cross-feasibility: lm variants against ipopt, ipopt against lm.
  auto count_true = [](const std::vector<bool>& v) {
    int n = 0;
    for (bool b : v) n += b;
    return n;
  };
  Json out = Json::Array();
  const double baseline_ms = 760.0;  // the authors' published time per plan
  if (!json)
    std::printf("%-11s %10s %10s %8s %9s %22s %10s\n", "solver", "median ms", "p99 ms", "rounds",
                "feasible", "infeasible where other", "x vs 0.76s");
  for (size_t s = 0; s < stats.size(); ++s) {
    const SolverStats& st = stats[s];
    const std::vector<bool>& other = s == 2 || s == 3 ? stats[0].feasible : stats[2].feasible;
    int other_feasible = 0, missed = 0;
    for (int i = 0; i < count; ++i) {
      if (other[i]) {
        other_feasible++;
        if (!st.feasible[i]) missed++;
      }
    }
    const double med = Median(st.ms), p99 = Percentile(st.ms, 99);
    const double feasible_rate = static_cast<double>(count_true(st.feasible)) / count;
    const double miss_rate = other_feasible ? static_cast<double>(missed) / other_feasible : 0.0;
    if (json) {
      out.Push(Json::Object()
                   .Set("solver", st.name)
                   .Set("median_ms", med)
                   .Set("p99_ms", p99)
                   .Set("rounds_mean", st.rounds_sum / count)
                   .Set("feasible_rate", feasible_rate)
                   .Set("infeasible_where_other_feasible", miss_rate)
                   .Set("speedup_vs_paper_0_76s", baseline_ms / med)
                   .Set("states", count));
    } else {
      std::printf("%-11s %10.4f %10.4f %8.2f %8.2f%% %21.2f%% %10.0f\n", st.name.c_str(), med, p99,
                  st.rounds_sum / count, 100 * feasible_rate, 100 * miss_rate, baseline_ms / med);
    }
  }
  if (json) {
    std::printf("%s\n", out.Dump().c_str());
  } else {
    std::printf("'other' is ipopt for the lm rows and lm (tuned) for the ipopt rows.\n");
  }
  return 0;
}

}  // namespace semdp::app
