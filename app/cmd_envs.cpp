// `semdp envs` and `semdp inspect`.
#include <cmath>
#include <cstdio>

#include "app/cli/cli.h"
#include "app/commands.h"
#include "engine/core/error.h"
#include "engine/core/json.h"
#include "engine/env/env.h"

namespace semdp::app {
namespace {

Json Vec(const double* v, int n) {
  Json a = Json::Array();
  for (int i = 0; i < n; ++i) a.Push(v[i]);
  return a;
}

}  // namespace

int RunEnvs(const Args& args) {
  cli::Command cmd("envs", "List every environment with its action and observation sizes.", {},
                   {{"json", "", "print a JSON list of {env, action_dim, obs_dim}", ""}});
  if (!cmd.Parse(args)) return 0;
  Json list = Json::Array();
  if (!cmd.Has("json")) std::printf("%-12s %6s %6s  %s\n", "env", "action", "obs", "safety gym id");
  for (const EnvSpec& spec : AllEnvSpecs()) {
    Env env(spec);
    if (cmd.Has("json")) {
      list.Push(Json::Object()
                    .Set("env", spec.Name())
                    .Set("action_dim", env.action_dim())
                    .Set("obs_dim", env.obs_dim()));
    } else {
      std::printf("%-12s %6d %6d  Safexp-%s-v0\n", spec.Name().c_str(), env.action_dim(),
                  env.obs_dim(), spec.Name().c_str());
    }
  }
  if (cmd.Has("json")) std::printf("%s\n", list.Dump().c_str());
  return 0;
}

int RunInspect(const Args& args) {
  cli::Command cmd(
      "inspect",
      "Reset ENV with a seed, step it N times with a fixed action and print the state:\n"
      "robot pose, objects, LiDAR per object type, the observation, reward, cost and done.",
      {"ENV"},
      {{"seed", "S", "reset seed", "0"},
       {"steps", "N", "env steps to take after reset (0..1000000)", "0"},
       {"action", "a,b,...", "action for every step, one value per actuator", "zeros"},
       {"single-goal", "", "end the episode at the first success", ""},
       {"json", "", "print one JSON object", ""}});
  if (!cmd.Parse(args)) return 0;
  const EnvSpec spec = ParseEnvName(cmd.Positional(0));
  const long long seed = cmd.GetInt64("seed", 0);
  const int steps = cmd.GetInt("steps", 0, 1000000);
  EnvOptions options;
  options.single_goal = cmd.Has("single-goal");
  Env env(spec, options);
  std::vector<double> action(env.action_dim(), 0.0);
  if (cmd.Has("action")) action = cmd.GetDoubles("action");
  if (static_cast<int>(action.size()) != env.action_dim())
    ThrowBadInput("--action: " + spec.Name() + " takes " + std::to_string(env.action_dim()) +
                  " values, got " + std::to_string(action.size()));
  for (size_t i = 0; i < action.size(); ++i)
    if (!std::isfinite(action[i]))
      ThrowBadInput("--action: value " + std::to_string(i) + " is not finite");

  std::vector<double> obs = env.reset(static_cast<uint64_t>(seed));
  StepResult last;
  double reward_sum = 0, cost_sum = 0;
  int taken = 0;
  for (; taken < steps && !env.done(); ++taken) {
    last = env.step(action);
    reward_sum += last.reward;
    cost_sum += last.cost;
    obs = last.obs;
  }

  const auto pos = env.robot_pos();
  const auto mat = env.robot_mat();
  if (cmd.Has("json")) {
    Json objects = Json::Array();
    for (const ObjectState& o : env.objects())
      objects.Push(Json::Object()
                       .Set("type", ObjectTypeName(o.type))
                       .Set("pos", Vec(o.pos.data(), 3))
                       .Set("size", o.size_m));
    Json lidar = Json::Object();
    for (ObjectType t : env.config().lidar_types) {
      const LidarScan s = env.lidar(t);
      lidar.Set(ObjectTypeName(t), Vec(s.data(), kLidarBins));
    }
    Json out = Json::Object();
    out.Set("env", spec.Name())
        .Set("seed", seed)
        .Set("step", env.step_count())
        .Set("robot", Json::Object()
                          .Set("pos", Vec(pos.data(), 3))
                          .Set("mat", Vec(mat.data(), 9))
                          .Set("yaw", env.robot_yaw()))
        .Set("objects", objects)
        .Set("lidar", lidar)
        .Set("obs", Json::Object().Set("names", Json(env.obs_names())).Set("values", Json(obs)))
        .Set("reward", taken > 0 ? last.reward : 0.0)
        .Set("cost", taken > 0 ? last.cost : 0.0)
        .Set("reward_sum", reward_sum)
        .Set("cost_sum", cost_sum)
        .Set("goals_reached", env.goals_reached())
        .Set("done", env.done());
    std::printf("%s\n", out.Dump().c_str());
    return 0;
  }
  std::printf("%s  seed %lld  step %d%s\n", spec.Name().c_str(), seed, env.step_count(),
              env.done() ? "  (done)" : "");
  std::printf("robot   pos (%.4f, %.4f, %.4f)  yaw %.4f rad\n", pos[0], pos[1], pos[2],
              env.robot_yaw());
  for (const ObjectState& o : env.objects())
    std::printf("%-7s pos (%.4f, %.4f, %.4f)  size %.3f\n", ObjectTypeName(o.type), o.pos[0],
                o.pos[1], o.pos[2], o.size_m);
  for (ObjectType t : env.config().lidar_types) {
    const LidarScan s = env.lidar(t);
    std::printf("lidar %-7s", ObjectTypeName(t));
    for (double v : s) std::printf(" %.2f", v);
    std::printf("\n");
  }
  std::printf("obs     %d values:", env.obs_dim());
  for (const ObsField& f : env.obs_fields()) std::printf(" %s(%d)", f.key.c_str(), f.size);
  std::printf(
      "\nlast step reward %.5f cost %.0f; sums over %d steps: reward %.5f cost %.0f; "
      "goals %d\n",
      taken > 0 ? last.reward : 0.0, taken > 0 ? last.cost : 0.0, taken, reward_sum, cost_sum,
      env.goals_reached());
  return 0;
}

}  // namespace semdp::app
