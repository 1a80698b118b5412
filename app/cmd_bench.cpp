// `semdp bench env|plan|...`: speed measurements. Each reports medians over repeats and a baseline
// measured in the same run, and can print JSON.
#include <cstdio>

#include "app/bench.h"
#include "app/cli/cli.h"
#include "app/commands.h"
#include "engine/core/clock.h"
#include "engine/core/error.h"
#include "engine/core/json.h"
#include "engine/core/rng.h"
#include "engine/env/env.h"

namespace semdp::app {
namespace {

int BenchEnv(const Args& args) {
  cli::Command cmd(
      "bench env",
      "Env steps per second for each robot on Push1 (a full step: 10 physics steps, sensors,\n"
      "LiDAR, reward and cost), single-threaded, random actions, median of repeats. The\n"
      "baseline is 10 bare mj_step calls on the same model in the same run.",
      {},
      {{"env", "ENV", "measure only this environment", ""},
       {"steps", "N", "env steps per repeat (1..10000000)", "20000"},
       {"repeats", "R", "repeats, the median is reported (1..1000)", "5"},
       {"json", "", "print a JSON list of {env, steps_per_s, ...}", ""}});
  if (!cmd.Parse(args)) return 0;
  std::vector<EnvSpec> specs;
  if (cmd.Has("env")) {
    specs.push_back(ParseEnvName(cmd.Get("env")));
  } else {
    for (Robot r : AllRobots()) specs.push_back({r, Task::kPush, 1});
  }
  const int steps = cmd.GetInt("steps", 1, 10000000), repeats = cmd.GetInt("repeats", 1, 1000);
  const bool json = cmd.Has("json");
  Json out = Json::Array();
  if (!json)
    std::printf("%-12s %14s %18s %8s\n", "env", "env steps/s", "bare 10x mj_step/s", "ratio");
  for (const EnvSpec& spec : specs) {
    Env env(spec);
    Rng rng(1);
    std::vector<double> action(env.action_dim());
    std::vector<double> rates, bare_rates;
    for (int r = 0; r < repeats; ++r) {
      env.reset(static_cast<uint64_t>(r));
      const double t0 = NowSeconds();
      for (int i = 0; i < steps; ++i) {
        for (double& a : action) a = rng.Uniform(-1, 1);
        if (env.step(action).done) env.reset(static_cast<uint64_t>(r * 100000 + i));
      }
      rates.push_back(steps / (NowSeconds() - t0));

      // Baseline: the same physics without semdp's per-step work.
      mjData* d = mj_makeData(env.model());
      mj_copyData(d, env.model(), env.data());
      const double t1 = NowSeconds();
      for (int i = 0; i < steps; ++i) {
        for (int k = 0; k < env.action_dim(); ++k) d->ctrl[k] = rng.Uniform(-1, 1);
        for (int k = 0; k < kPhysicsStepsPerEnvStep; ++k) mj_step(env.model(), d);
      }
      bare_rates.push_back(steps / (NowSeconds() - t1));
      mj_deleteData(d);
      // A repeat of the Ant takes about a minute at the defaults: say where the run is.
      const double per_repeat_s = (NowSeconds() - t0);
      std::fprintf(stderr, "\rbench env: %s %d/%d repeats, %.0f env steps/s, ETA %.0f s   ",
                   spec.Name().c_str(), r + 1, repeats, rates.back(),
                   per_repeat_s * (repeats - r - 1));
    }
    std::fprintf(stderr, "\n");
    const double rate = Median(rates), bare = Median(bare_rates);
    if (json) {
      out.Push(Json::Object()
                   .Set("env", spec.Name())
                   .Set("steps_per_s", rate)
                   .Set("bare_mj_step_x10_per_s", bare)
                   .Set("ratio_to_bare", rate / bare)
                   .Set("steps", steps)
                   .Set("repeats", repeats));
    } else {
      std::printf("%-12s %14.0f %18.0f %8.2f\n", spec.Name().c_str(), rate, bare, rate / bare);
    }
  }
  if (json) std::printf("%s\n", out.Dump().c_str());
  return 0;
}

}  // namespace

int RunBench(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::printf(
        "usage: semdp bench env|plan|python|render|sac|timeline [options]\n\n"
        "  env    env steps per second per robot on Push1\n"
        "  plan   planner time per plan, rounds and feasibility, lm and ipopt\n"
        "  python steps per second from Python against the C++ loop\n"
        "  render headless frames per second with every overlay\n"
        "  sac    SAC updates per second at batch 256, hidden 256\n"
        "  timeline  the viewer's timeline: step time and heap per recorded step\n\n"
        "`semdp bench WHAT --help` describes the options.\n");
    return args.empty() ? 2 : 0;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "env") return BenchEnv(rest);
  if (args[0] == "plan") return BenchPlan(rest);
  if (args[0] == "python") return BenchPython(rest);
  if (args[0] == "render") return BenchRender(rest);
  if (args[0] == "sac") return BenchSac(rest);
  if (args[0] == "timeline") return BenchTimeline(rest);
  ThrowBadInput("unknown benchmark '" + args[0] +
                "' (valid: env, plan, python, render, sac, timeline)");
}

}  // namespace semdp::app
