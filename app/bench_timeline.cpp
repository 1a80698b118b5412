// `semdp bench timeline`: what the viewer's scrubbing timeline costs. An episode of the SE-MDP
// loop (scripted subgoals) is stepped with a snapshot recorded after every env step, as the
// viewer does, and without, the baseline in the same run: the time per env step of each, and
// the heap the recorded snapshots hold per step (glibc's mallinfo2 before and after each
// episode, less the growth of the unrecorded one).
#include <malloc.h>

#include <cstdio>

#include "app/bench.h"
#include "app/cli/cli.h"
#include "engine/core/clock.h"
#include "engine/core/json.h"
#include "engine/env/env.h"
#include "engine/loop/loop_driver.h"

namespace semdp::app {
namespace {

size_t HeapInUseBytes() {
  return mallinfo2().uordblks;
}

struct TimelineRun {
  double steps_per_s = 0;
  double bytes_per_step = 0;  // the heap the episode grew by, per env step
  int plans = 0;
};

// One episode from `seed`, `steps` env steps (or to its end), with or without the timeline.
TimelineRun RunEpisode(Env* env, const LoopSettings& loop, uint64_t seed, int steps, bool record) {
  ScriptedSubgoalPolicy policy;
  LoopDriver driver(env, &policy, loop);
  driver.Reset(seed);
  const size_t heap0 = HeapInUseBytes();
  const double t0 = NowSeconds();
  int done = 0;
  for (; done < steps && !env->done(); ++done) {
    driver.Step();
    if (record) driver.Record();
  }
  TimelineRun r;
  r.steps_per_s = done / (NowSeconds() - t0);
  r.bytes_per_step = (static_cast<double>(HeapInUseBytes()) - heap0) / std::max(done, 1);
  r.plans = driver.loop()->plans();
  return r;
}

}  // namespace

int BenchTimeline(const Args& args) {
  cli::Command cmd(
      "bench timeline",
      "The viewer's timeline: an episode of ENV run by the SE-MDP loop with scripted subgoals,\n"
      "with a snapshot recorded after every env step (as the viewer keeps them) and without\n"
      "(the baseline, in the same run). Env steps per second of each (median of repeats) and\n"
      "the heap the snapshots hold per recorded step.",
      {},
      {{"env", "ENV", "the environment", "PointPush1"},
       {"solver", "lm|ipopt", "the planner's backend", "lm"},
       {"waypoints", "N", "waypoints per plan (2..1000)", "30"},
       {"steps", "N", "env steps per episode (1..1000)", "1000"},
       {"repeats", "R", "repeats, the median is reported (1..1000)", "5"},
       {"json", "", "print the result as JSON", ""}});
  if (!cmd.Parse(args)) return 0;
  const EnvSpec spec = ParseEnvName(cmd.Get("env"));
  LoopSettings loop;
  loop.solver = ParseSolverName(cmd.Get("solver"));
  loop.waypoints = cmd.GetInt("waypoints", 2, 1000);
  const int steps = cmd.GetInt("steps", 1, 1000), repeats = cmd.GetInt("repeats", 1, 1000);
  Env env(spec);
  // The planner's one-time allocations (ipopt's are tens of MB) before anything is measured.
  RunEpisode(&env, loop, 0, 20, false);
  std::vector<double> with, without, bytes;
  int plans = 0;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = NowSeconds();
    // The same episode both ways; the order alternates so neither always runs on a warm cache.
    const bool first_recorded = r % 2 == 0;
    TimelineRun a = RunEpisode(&env, loop, static_cast<uint64_t>(r), steps, first_recorded);
    TimelineRun b = RunEpisode(&env, loop, static_cast<uint64_t>(r), steps, !first_recorded);
    if (!first_recorded) std::swap(a, b);
    with.push_back(a.steps_per_s);
    without.push_back(b.steps_per_s);
    bytes.push_back(a.bytes_per_step - b.bytes_per_step);  // the timeline's share
    plans = a.plans;
    std::fprintf(stderr, "\rbench timeline: %s %d/%d repeats, ETA %.0f s   ", spec.Name().c_str(),
                 r + 1, repeats, (NowSeconds() - t0) * (repeats - r - 1));
  }
  std::fprintf(stderr, "\n");
  const double rate = Median(with), bare = Median(without), per_step = Median(bytes);
  if (cmd.Has("json")) {
    std::printf("%s\n", Json::Object()
                            .Set("env", spec.Name())
                            .Set("solver", SolverName(loop.solver))
                            .Set("waypoints", loop.waypoints)
                            .Set("steps", steps)
                            .Set("repeats", repeats)
                            .Set("plans", plans)
                            .Set("recorded_steps_per_s", rate)
                            .Set("unrecorded_steps_per_s", bare)
                            .Set("ratio_to_unrecorded", rate / bare)
                            .Set("heap_bytes_per_recorded_step", per_step)
                            .Dump()
                            .c_str());
  } else {
    std::printf("%s, %s, %d waypoints, %d env steps (%d plans), median of %d:\n",
                spec.Name().c_str(), SolverName(loop.solver), loop.waypoints, steps, plans,
                repeats);
    std::printf("  recorded    %10.0f env steps/s\n  unrecorded  %10.0f env steps/s\n", rate, bare);
    std::printf("  ratio       %10.3f\n  timeline    %10.1f KB of heap per recorded step\n",
                rate / bare, per_step / 1e3);
  }
  return 0;
}

}  // namespace semdp::app
