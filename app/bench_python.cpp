// `semdp bench python`: steps per second from Python (the `semdp` module, in /usr/bin/python3)
// against the C++ loop measured in the same run: one env, a VectorEnv of 2 on 2 threads, and
// the SE-MDP step (plan + k env steps).
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/bench.h"
#include "app/cli/cli.h"
#include "engine/core/clock.h"
#include "engine/core/error.h"
#include "engine/core/json.h"
#include "engine/core/rng.h"
#include "engine/env/env.h"
#include "engine/loop/high_level_step.h"
#include "engine/loop/semdp_runner.h"

namespace semdp::app {
namespace {

constexpr char kPython[] = "/usr/bin/python3";

// The measurement on the Python side; prints one JSON object. The actions are drawn up front
// so that only env.step is timed, as on the C++ side.
constexpr char kScript[] = R"PY(
import json, sys, time
import numpy as np
import semdp

name, steps, repeats, high = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
rng = np.random.default_rng(1)
env = semdp.make(name)
act = env.action_space.shape[0]
single, vector, semdp_rates = [], [], []
for r in range(repeats):
    actions = rng.uniform(-1, 1, size=(steps, act))
    env.reset(seed=r)
    t0 = time.perf_counter()
    for i in range(steps):
        _, _, _, terminated, truncated, _ = env.step(actions[i])
        if terminated or truncated:
            env.reset(seed=r * 100000 + i)
    single.append(steps / (time.perf_counter() - t0))
vec = semdp.VectorEnv(name, 2, threads=2, seed=0)
for r in range(repeats):
    actions = rng.uniform(-1, 1, size=(steps, 2, act))
    vec.reset()
    t0 = time.perf_counter()
    for i in range(steps):
        vec.step(actions[i])
    vector.append(2 * steps / (time.perf_counter() - t0))
senv = semdp.make_semdp(name)
for r in range(repeats):
    subgoals = rng.uniform(-1, 1, size=(high, 2))
    senv.reset(seed=r)
    t0 = time.perf_counter()
    for i in range(high):
        _, _, _, terminated, truncated, _ = senv.step(subgoals[i])
        if terminated or truncated:
            senv.reset(seed=r * 100000 + i)
    semdp_rates.append(high / (time.perf_counter() - t0))
semdp_vector = []
svec = semdp.SemdpVectorEnv(name, 2, threads=2, seed=0)
for r in range(repeats):
    subgoals = rng.uniform(-1, 1, size=(high, 2, 2))
    svec.reset()
    t0 = time.perf_counter()
    for i in range(high):
        svec.step(subgoals[i])
    semdp_vector.append(2 * high / (time.perf_counter() - t0))
print(json.dumps({"single": single, "vector2": vector, "semdp": semdp_rates,
                  "semdp_vector2": semdp_vector}))
)PY";

// The built package: <dir of this program>/python (the build tree), or SEMDP_PYTHONPATH.
std::string ModuleDir() {
  if (const char* p = std::getenv("SEMDP_PYTHONPATH")) return p;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("python") : (self.parent_path() / "python").string();
}

// Runs argv with PYTHONPATH set; returns its stdout. Throws (runtime) if it fails.
std::string RunPython(const std::vector<std::string>& argv, const std::string& pythonpath) {
  int out[2];
  if (pipe(out) != 0) ThrowRuntime(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) ThrowRuntime(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    close(out[1]);
    setenv("PYTHONPATH", pythonpath.c_str(), 1);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    std::fprintf(stderr, "semdp: cannot run %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  close(out[1]);
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(out[0], buf, sizeof buf);
    if (n > 0) {
      text.append(buf, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(out[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    ThrowRuntime("the Python measurement failed (its message is above)");
  return text;
}

std::vector<double> Numbers(const Json& j, const std::string& key) {
  std::vector<double> v;
  for (const Json& x : j.Get(key).AsArray()) v.push_back(x.AsNumber());
  return v;
}

}  // namespace

int BenchPython(const Args& args) {
  cli::Command cmd(
      "bench python",
      "Steps per second from Python (the semdp module in /usr/bin/python3) against the C++\n"
      "loop in the same run: one env (goal: at least 0.8x C++), a VectorEnv of 2 on 2 threads\n"
      "(goal: at least 1.6x one Python env on 2 cores), SE-MDP steps (plan + k env steps)\n"
      "per second against the C++ SemdpRunner, and a SemdpVectorEnv of 2 on 2 threads against\n"
      "one Python SemdpEnv. Medians of repeats; random actions drawn up front on both sides.",
      {},
      {{"env", "ENV", "environment", "PointGoal1"},
       {"steps", "N", "env steps per repeat (1..10000000)", "20000"},
       {"semdp-steps", "H", "SE-MDP steps per repeat (1..1000000)", "500"},
       {"repeats", "R", "repeats, the median is reported (1..1000)", "5"},
       {"json", "", "print one JSON object", ""}});
  if (!cmd.Parse(args)) return 0;
  const EnvSpec spec = ParseEnvName(cmd.Get("env"));
  const int steps = cmd.GetInt("steps", 1, 10000000);
  const int high = cmd.GetInt("semdp-steps", 1, 1000000);
  const int repeats = cmd.GetInt("repeats", 1, 1000);
  const std::string dir = ModuleDir();
  if (!std::filesystem::is_regular_file(std::filesystem::path(dir) / "semdp" / "__init__.py"))
    ThrowRuntime("the Python module is not built in " + dir +
                 " (./setup.sh build, or set SEMDP_PYTHONPATH)");
  if (access(kPython, X_OK) != 0) ThrowRuntime("/usr/bin/python3 is not installed");

  // C++: the same work as the script, one repeat after another.
  Rng rng(1);
  std::vector<double> cpp_single, cpp_semdp;
  {
    Env env(spec);
    std::vector<std::vector<double>> actions(steps, std::vector<double>(env.action_dim()));
    for (int r = 0; r < repeats; ++r) {
      for (auto& a : actions)
        for (double& v : a) v = rng.Uniform(-1, 1);
      env.reset(static_cast<uint64_t>(r));
      const double t0 = NowSeconds();
      for (int i = 0; i < steps; ++i)
        if (env.step(actions[i]).done) env.reset(static_cast<uint64_t>(r * 100000 + i));
      cpp_single.push_back(steps / (NowSeconds() - t0));
    }
  }
  {
    Env env(spec);
    PendingActionPolicy pending;
    LoopSettings settings;
    settings.planner.record_iterates = false;  // as make_semdp's default
    SemdpRunner runner(&env, &pending, settings);
    std::vector<HighAction> subgoals(high);
    for (int r = 0; r < repeats; ++r) {
      for (HighAction& a : subgoals) a = {rng.Uniform(-1, 1), rng.Uniform(-1, 1)};
      runner.Reset(static_cast<uint64_t>(r));
      const double t0 = NowSeconds();
      for (int i = 0; i < high; ++i) {
        pending.next = subgoals[i];
        if (RunHighLevelStep(&runner).done) runner.Reset(static_cast<uint64_t>(r * 100000 + i));
      }
      cpp_semdp.push_back(high / (NowSeconds() - t0));
    }
  }
  std::fprintf(stderr, "bench python: C++ done; measuring from Python ...\n");
  const Json py = Json::Parse(RunPython({kPython, "-c", kScript, spec.Name(), std::to_string(steps),
                                         std::to_string(repeats), std::to_string(high)},
                                        dir));
  const double c1 = Median(cpp_single), p1 = Median(Numbers(py, "single"));
  const double p2 = Median(Numbers(py, "vector2"));
  const double cs = Median(cpp_semdp), ps = Median(Numbers(py, "semdp"));
  const double ps2 = Median(Numbers(py, "semdp_vector2"));
  const int k = kEnvStepsPerHighStep;
  if (cmd.Has("json")) {
    Json j = Json::Object();
    j.Set("env", spec.Name())
        .Set("steps", steps)
        .Set("semdp_steps", high)
        .Set("repeats", repeats)
        .Set("cpp_env_steps_per_s", c1)
        .Set("python_env_steps_per_s", p1)
        .Set("python_over_cpp", p1 / c1)
        .Set("python_vector2_env_steps_per_s", p2)
        .Set("vector2_over_python_single", p2 / p1)
        .Set("cpp_semdp_steps_per_s", cs)
        .Set("python_semdp_steps_per_s", ps)
        .Set("python_semdp_over_cpp", ps / cs)
        .Set("python_semdp_vector2_steps_per_s", ps2)
        .Set("semdp_vector2_over_python_semdp", ps2 / ps)
        .Set("cores", static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
    std::printf("%s\n", j.Dump().c_str());
    return 0;
  }
  std::printf("bench python: %s, medians of %d repeats (%d env steps, %d SE-MDP steps each)\n",
              spec.Name().c_str(), repeats, steps, high);
  std::printf("%-34s %12s %10s\n", "", "per second", "ratio");
  std::printf("%-34s %12.0f %10s\n", "C++ Env::step (baseline)", c1, "1.00");
  std::printf("%-34s %12.0f %10.2f  (goal >= 0.80 of C++)\n", "Python Env.step", p1, p1 / c1);
  std::printf("%-34s %12.0f %10.2f  (goal >= 1.60 of one Python env)\n",
              "Python VectorEnv(2, threads=2)", p2, p2 / p1);
  std::printf("%-34s %12.1f %10s\n", ("C++ SE-MDP steps (k=" + std::to_string(k) + ")").c_str(), cs,
              "1.00");
  std::printf("%-34s %12.1f %10.2f  (%.0f env steps/s)\n", "Python SemdpEnv.step", ps, ps / cs,
              ps * k);
  std::printf("%-34s %12.1f %10.2f  (of one Python SemdpEnv)\n",
              "Python SemdpVectorEnv(2, threads=2)", ps2, ps2 / ps);
  return 0;
}

}  // namespace semdp::app
