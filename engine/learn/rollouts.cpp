#include "engine/learn/rollouts.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "engine/core/error.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/follower_task.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/raw_action_runner.h"
#include "engine/learn/sac_policies.h"

namespace semdp::learn {

EvalEpisode LoopEpisode(SemdpRunner* runner, const Env& env, uint64_t seed) {
  runner->Reset(seed);
  std::vector<double> plan_ms;  // collected here, not kept in the loop's (snapshotted) state
  while (!env.done())
    if (runner->Step().planned) plan_ms.push_back(runner->plan().trace.ms_total);
  return {runner->episode_reward(), runner->episode_cost(), env.goals_reached() > 0,
          env.goals_reached(),      env.step_count(),       runner->last_step().env.info.flipped,
          std::move(plan_ms)};
}

void MeanStd(const std::vector<double>& v, double* mean, double* std_dev) {
  double s = 0, s2 = 0;
  for (double x : v) s += x;
  *mean = v.empty() ? 0 : s / static_cast<double>(v.size());
  for (double x : v) s2 += (x - *mean) * (x - *mean);
  *std_dev = v.size() < 2 ? 0 : std::sqrt(s2 / static_cast<double>(v.size()));
}

double StandardError(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  double mean, pop_std;
  MeanStd(v, &mean, &pop_std);
  // sqrt(SS / (n - 1)) / sqrt(n) = sqrt(SS / n) / sqrt(n - 1).
  return pop_std / std::sqrt(static_cast<double>(v.size() - 1));
}

std::vector<EvalEpisode> PolicyEpisodes(Env* env, SacAgent* agent, bool semdp,
                                        const LoopSettings& loop, int n, uint64_t seed) {
  std::vector<EvalEpisode> out;
  if (semdp) {
    SacSubgoalPolicy policy(agent, true);
    LoopSettings with_loader = loop;
    if (!with_loader.load_follower) with_loader.load_follower = LoadLearnedFollower;
    SemdpRunner r(env, &policy, with_loader);
    for (int e = 0; e < n; ++e) out.push_back(LoopEpisode(&r, *env, seed + e));
    return out;
  }
  RawActionRunner r(env, agent);  // as `record` steps it
  for (int e = 0; e < n; ++e) {
    r.Reset(seed + e);
    EvalEpisode ep;
    while (!env->done()) {
      r.Step();
      ep.flipped = r.last_step().info.flipped;
    }
    ep.reward = r.episode_reward();
    ep.cost = r.episode_cost();
    ep.success = env->goals_reached() > 0;
    ep.goals = env->goals_reached();
    ep.steps = env->step_count();
    out.push_back(std::move(ep));
  }
  return out;
}

std::vector<EvalEpisode> FollowerEpisodes(Robot robot, SacAgent* agent, int n, uint64_t seed,
                                          const FollowerTaskOptions& options) {
  FollowerTask task(robot, options);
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

std::vector<EvalEpisode> RunEpisodes(int n, int threads,
                                     const std::function<EpisodeWorker()>& make_worker,
                                     const EpisodeDone& on_episode) {
  std::vector<EvalEpisode> out(std::max(n, 0));
  threads = std::clamp(threads, 1, std::max(1, n));
  if (threads == 1) {
    const EpisodeWorker run = make_worker();
    for (int i = 0; i < n; ++i) {
      out[i] = run(i);
      if (on_episode) on_episode(i, out[i]);
    }
    return out;
  }
  // Built here, one after the other (MuJoCo's model compiler is not documented as thread-safe).
  std::vector<EpisodeWorker> workers;
  for (int t = 0; t < threads; ++t) workers.push_back(make_worker());
  std::vector<char> ready(n, 0);
  std::atomic<int> next{0};
  std::mutex mu;
  std::condition_variable cv;
  std::exception_ptr error;
  auto work = [&](int t) {
    try {
      for (int i = next++; i < n; i = next++) {
        EvalEpisode ep = workers[t](i);
        std::lock_guard<std::mutex> lock(mu);
        out[i] = std::move(ep);
        ready[i] = 1;
        cv.notify_one();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
      next = n;  // the other workers stop after their episode
      cv.notify_one();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
  try {
    std::unique_lock<std::mutex> lock(mu);
    for (int delivered = 0; delivered < n; ++delivered) {
      cv.wait(lock, [&] { return ready[delivered] || error; });
      if (error) break;
      if (on_episode) {
        lock.unlock();  // out[delivered] is final: no worker writes it again
        on_episode(delivered, out[delivered]);
        lock.lock();
      }
    }
  } catch (...) {  // from on_episode: stop the workers before passing it on
    std::lock_guard<std::mutex> lock(mu);
    if (!error) error = std::current_exception();
    next = n;
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

std::vector<EvalEpisode> EvaluateCheckpoint(const std::string& path, const std::string& env_name,
                                            int episodes, uint64_t seed, bool single_goal,
                                            const LoopSettings& loop, const EpisodeDone& on_episode,
                                            int threads) {
  return EvaluateCheckpoint(path, ReadCheckpointHeader(path), env_name, episodes, seed, single_goal,
                            loop, on_episode, threads);
}

std::vector<EvalEpisode> EvaluateCheckpoint(const std::string& path, const Json& header,
                                            const std::string& env_name, int episodes,
                                            uint64_t seed, bool single_goal,
                                            const LoopSettings& loop, const EpisodeDone& on_episode,
                                            int threads) {
  const SacConfig cfg = SacConfigFromJson(header.Get("config"));
  const EnvSpec spec = ParseEnvName(env_name);
  if (header.Get("env").AsString() != spec.Name())
    ThrowBadInput(path + " was trained on " + header.Get("env").AsString() + ", not " +
                  spec.Name());
  RequireTrainedPolicy(path, header);
  const bool semdp = IsSemdpMethod(header.Get("method").AsString());
  EnvOptions eo;
  eo.single_goal = single_goal;
  // Per thread: an env, a copy of the agent and, for the SE-MDP, one runner (its follower is
  // loaded once, not per episode).
  struct Worker {
    Worker(const EnvSpec& spec, const EnvOptions& eo, const SacConfig& cfg)
        : env(spec, eo), agent(cfg, 0), policy(&agent, true) {}
    Env env;
    SacAgent agent;
    SacSubgoalPolicy policy;
    std::unique_ptr<SemdpRunner> runner;
  };
  auto make_worker = [&]() -> EpisodeWorker {
    auto w = std::make_shared<Worker>(spec, eo, cfg);
    LoadCheckpoint(path, &w->agent);
    if (!semdp)
      return [w, seed](int i) {
        return PolicyEpisodes(&w->env, &w->agent, false, {}, 1, seed + i)[0];
      };
    LoopSettings with_loader = loop;
    if (!with_loader.load_follower) with_loader.load_follower = LoadLearnedFollower;
    w->runner = std::make_unique<SemdpRunner>(&w->env, &w->policy, with_loader);
    return [w, seed](int i) { return LoopEpisode(w->runner.get(), w->env, seed + i); };
  };
  return RunEpisodes(episodes, threads, make_worker, on_episode);
}

}  // namespace semdp::learn
