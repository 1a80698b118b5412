#include "engine/learn/trainer.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <optional>
#include <sstream>

#include "engine/core/clock.h"
#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/json.h"
#include "engine/core/line_plot.h"
#include "engine/core/pair_runner.h"
#include "engine/learn/follower_task.h"
#include "engine/learn/gemm.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/resume_state.h"
#include "engine/learn/rollouts.h"
#include "engine/learn/sac_policies.h"
#include "engine/learn/training_log.h"
#include "engine/loop/high_level_step.h"

namespace semdp::learn {

const char* MethodName(Method m) {
  switch (m) {
    case Method::kSemdp:
      return "semdp";
    case Method::kSac:
      return "sac";
    case Method::kSacLagrangian:
      return "sac-lagrangian";
    case Method::kFollower:
      return "follower";
  }
  return "?";
}

Method ParseMethod(const std::string& name) {
  if (name == "semdp") return Method::kSemdp;
  if (name == "sac") return Method::kSac;
  if (name == "sac-lagrangian") return Method::kSacLagrangian;
  if (name == "follower") return Method::kFollower;
  ThrowBadInput("unknown method '" + name + "' (valid: semdp, sac, sac-lagrangian, follower)");
}

bool KeepHighLevelTransition(int steps_taken, int k, const std::vector<int>& goal_steps,
                             bool keep_flip_end) {
  if (steps_taken < k && !keep_flip_end) return false;  // the episode ended early
  for (int g : goal_steps)
    if (g != k - 1) return false;  // the goal was met before the last step
  return true;
}

struct Trainer::Impl {
  TrainOptions o;
  EnvSpec spec;
  std::unique_ptr<Env> env;
  std::unique_ptr<FollowerTask> task;  // kFollower: its own env (robot, Goal0 or Push0)
  std::vector<double> task_obs;
  std::unique_ptr<SacAgent> agent;
  std::unique_ptr<ReplayBuffer> replay;
  PendingActionPolicy pending{"trainer"};
  std::unique_ptr<SemdpRunner> runner;
  // --threads 2 in the SE-MDP: the SAC update beside the step's planning and following.
  std::unique_ptr<PairRunner> overlap;
  Rng explore_rng{0};
  long long env_steps = 0, high_steps = 0, episodes = 0;
  double lagrange = 0;
  TrainingLog log;
  std::deque<double> recent_r, recent_c;
  double wall0 = 0, wall_before = 0;
  std::string log_path, ckpt_path, plot_path, replay_path, notice;

  explicit Impl(const TrainOptions& opt) : o(opt), spec(ParseEnvName(opt.env)) {
    if (o.env_steps < 1) ThrowBadInput("--steps must be positive");
    if (o.eval_episodes < 1) ThrowBadInput("--eval-episodes must be positive");
    if (o.threads != 1 && o.threads != 2) ThrowBadInput("--threads must be 1 or 2");
    // The multiplier's dual ascent needs a reachable limit and a positive step.
    if (!(o.cost_limit >= 0)) ThrowBadInput("--cost-limit must be a cost per episode >= 0");
    if (!(o.lagrange_lr > 0)) ThrowBadInput("the Lagrange multiplier's step must be positive");
    if (o.method == Method::kFollower) {
      if (spec.robot == Robot::kMass)
        ThrowBadInput("the Mass robot's follower is analytic: nothing to train");
      task = std::make_unique<FollowerTask>(spec.robot, o.follower);  // checks the penalty
      spec = FollowerArenaSpec(spec.robot);  // the name its checkpoint has, in any arena
    } else {
      env = std::make_unique<Env>(spec);
    }
    o.sac.obs_dim = task ? task->obs_dim() : env->obs_dim();
    o.sac.act_dim = o.method == Method::kSemdp ? 2 : (task ? task->act_dim() : env->action_dim());
    if (o.method == Method::kSemdp)  // the Ant's shipped follower, or a clear error
      o.loop.follower_path =
          ResolveFollowerPath(spec.robot, o.loop.follower_path, AssetPath("policies"));
    log_path = o.out_dir + "/log.csv";
    ckpt_path = o.out_dir + "/checkpoint.bin";
    plot_path = o.out_dir + "/curves.png";
    replay_path = o.out_dir + "/replay.bin";
  }

  void Setup() {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec) ThrowBadInput("cannot create " + o.out_dir + ": " + ec.message());
    if (o.keep_actors) {
      std::filesystem::create_directories(o.out_dir + "/actors", ec);
      if (ec) ThrowBadInput("cannot create " + o.out_dir + "/actors: " + ec.message());
    }
    const bool have = std::filesystem::exists(ckpt_path);
    if (have && !o.resume)
      ThrowBadInput(o.out_dir + " already holds a run: pass --resume or choose another --out");
    if (o.resume && !have) ThrowBadInput("--resume: no checkpoint at " + ckpt_path);
    // The second core: in the SE-MDP the update runs beside the env steps (about as long as
    // it); a plain or follower run takes one env step per update, so there the twin critics
    // share the update instead. Either way the run is the same bit for bit.
    const bool two = o.threads == 2;
    agent = std::make_unique<SacAgent>(o.sac, o.seed, two && o.method != Method::kSemdp ? 2 : 1);
    overlap = std::make_unique<PairRunner>(two && o.method == Method::kSemdp);
    replay = std::make_unique<ReplayBuffer>(o.sac.obs_dim, o.sac.act_dim, o.sac.replay_capacity);
    explore_rng = Rng(o.seed ^ 0xe5c0ULL);
    if (o.resume) {
      const CheckpointInfo info = LoadCheckpoint(ckpt_path, agent.get());
      if (info.actor_only)
        ThrowBadInput(ckpt_path +
                      " is an exported policy (the actor only): it cannot resume a run");
      if (info.env != spec.Name() || info.method != MethodName(o.method))
        ThrowBadInput(ckpt_path + " is a " + info.method + " run on " + info.env + ", not " +
                      MethodName(o.method) + " on " + spec.Name());
      env_steps = info.env_steps;
      high_steps = info.high_steps;
      episodes = info.episodes;
      if (info.extra.Has("lagrange")) lagrange = info.extra.Get("lagrange").AsNumber();
      if (info.extra.Has("wall_s")) wall_before = info.extra.Get("wall_s").AsNumber();
      RestoreRngState(info.extra, ckpt_path, &explore_rng);
      KeepCheckpointFlipRule(info.extra);
      KeepCheckpointFollowerTask(info.extra);
      const std::string resume_notices = ResumeNotices(info, ckpt_path);
      if (!resume_notices.empty()) AddNotice(resume_notices);
      if (std::filesystem::exists(replay_path)) {
        const long long tag = replay->Load(replay_path);
        if (tag != env_steps)
          ThrowBadInput(replay_path + " is from env step " + std::to_string(tag) +
                        " but the checkpoint from " + std::to_string(env_steps) +
                        ": remove it to resume with an empty replay buffer");
      } else {
        AddNotice("no " + replay_path +
                  ": resuming with an empty replay buffer, so the run will not continue "
                  "exactly as an uninterrupted one");
      }
      // Keep the log rows up to the checkpoint; later ones belonged to the interrupted run.
      log.LoadUpTo(log_path, env_steps);
    }
    LoopSettings loop = o.loop;
    loop.load_follower = LoadLearnedFollower;
    loop.planner.adaptive_lambda = o.adaptive_lambda_in_training;
    loop.planner.record_iterates = false;
    if (o.method == Method::kSemdp)
      runner = std::make_unique<SemdpRunner>(env.get(), &pending, loop);
    ResetEpisode();
  }

  void ResetEpisode() {
    const uint64_t s = o.seed * 1000003ULL + static_cast<uint64_t>(episodes);
    if (runner)
      runner->Reset(s);
    else if (task)
      task_obs = task->Reset(s);
    else
      env->reset(s);
  }

  std::vector<double> Explore(int dim) {
    std::vector<double> a(dim);
    for (double& v : a) v = explore_rng.Uniform(-1, 1);
    return a;
  }

  // Plain SAC, SAC-Lagrangian and follower runs: store the step's transition, then update (so
  // the newest transition can be in the minibatch). Their steps are too short to overlap with
  // an update; SemdpStep below draws its minibatch first instead, to run the update beside it.
  void MaybeUpdate() {
    if (replay->size() > o.sac.batch) agent->Update(replay->Sample(o.sac.batch, &agent->rng()));
  }

  // One high-level step of the SE-MDP: plan once, follow for k env steps. The step's SAC
  // update draws its minibatch from the transitions stored before this step, so it needs
  // nothing the step computes and runs beside it (at once with --threads 2, else after it):
  // the update touches the agent, the step the env, runner and follower.
  void SemdpStep(double* ep_r, double* ep_c, int* goals) {
    const std::vector<double> obs = env->observation();
    const std::vector<double> a =
        high_steps < o.sac.random_steps ? Explore(2) : agent->Act(obs, false);
    pending.next = {a[0], a[1]};
    std::optional<Batch> batch;
    if (replay->size() > o.sac.batch) batch = replay->Sample(o.sac.batch, &agent->rng());
    HighLevelStep step;
    const auto follow = [&] { step = RunHighLevelStep(runner.get()); };
    const auto update = [&] {
      if (batch) agent->Update(*batch);
    };
    overlap->Run(follow, update);
    env_steps += step.env_steps;
    *goals += static_cast<int>(step.goal_steps.size());
    const bool terminal = o.flip_is_terminal && step.flipped;
    if (KeepHighLevelTransition(step.env_steps, o.loop.env_steps_per_high_step, step.goal_steps,
                                terminal))
      replay->Add(obs, a, step.reward, env->observation(), terminal);
    ++high_steps;
    *ep_r += step.reward;
    *ep_c += step.cost;
  }

  // One env step of plain SAC / SAC-Lagrangian on the raw actions.
  void RawStep(double* ep_r, double* ep_c, int* goals) {
    const std::vector<double> obs = env->observation();
    const std::vector<double> a =
        env_steps < o.sac.random_steps ? Explore(o.sac.act_dim) : agent->Act(obs, false);
    const StepResult s = env->step(a);
    ++env_steps;
    ++high_steps;
    const double shaped = s.reward - (o.method == Method::kSacLagrangian ? lagrange * s.cost : 0);
    replay->Add(obs, a, shaped, s.obs, o.flip_is_terminal && s.info.flipped);
    *ep_r += s.reward;
    *ep_c += s.cost;
    *goals += s.info.goal_met;
    MaybeUpdate();
  }

  // One env step of the follower task.
  void FollowerStep(double* ep_r, int* goals) {
    const std::vector<double> obs = task_obs;
    const std::vector<double> a =
        env_steps < o.sac.random_steps ? Explore(o.sac.act_dim) : agent->Act(obs, false);
    const FollowerTask::StepOut s = task->Step(a);
    ++env_steps;
    ++high_steps;
    replay->Add(obs, a, s.reward, s.obs, o.flip_is_terminal && s.flipped);
    task_obs = s.obs;
    *ep_r += s.reward;
    *goals += s.reached;
    MaybeUpdate();
  }

  Env& ActiveEnv() { return task ? task->env() : *env; }

  // A log row with the run's counters as they are now.
  void AddRow(const char* kind, long long episode, double reward, double cost, int goals) {
    TrainingLogRow row;
    row.kind = kind;
    row.env_steps = env_steps;
    row.high_steps = high_steps;
    row.episode = episode;
    row.reward = reward;
    row.cost = cost;
    row.goals = goals;
    row.lagrange = lagrange;
    row.alpha = agent->alpha();
    row.updates = agent->updates();
    row.wall_s = Wall();
    log.Add(row);
  }

  double Wall() const { return wall_before + NowSeconds() - wall0; }

  void Evaluate() {
    const std::vector<EvalEpisode> eps = RunEval(o.eval_episodes, o.seed + 777777ULL);
    for (size_t i = 0; i < eps.size(); ++i) {
      AddRow("eval", static_cast<long long>(i), eps[i].reward, eps[i].cost,
             task ? eps[i].goals : eps[i].success);
    }
  }

  std::vector<EvalEpisode> RunEval(int n, uint64_t seed) {
    if (task) {  // on the run's own targets, without the training-only penalty
      FollowerTaskOptions eval = o.follower;
      eval.flip_penalty = 0;
      return FollowerEpisodes(spec.robot, agent.get(), n, seed, eval);
    }
    Env eval_env(spec);
    LoopSettings loop = o.loop;
    loop.load_follower = LoadLearnedFollower;
    loop.planner.adaptive_lambda = true;  // adaptive at evaluation (reference section 2)
    loop.planner.record_iterates = false;
    return PolicyEpisodes(&eval_env, agent.get(), o.method == Method::kSemdp, loop, n, seed);
  }

  void WriteLogAndPlot() { log.Write(log_path, plot_path); }

  // A resumed run stores flips as its checkpoint says (checkpoints from before the option hold
  // no rule: flips were not terminal), so that it continues as it began.
  void KeepCheckpointFlipRule(const Json& extra) {
    const bool recorded = extra.Has("flip_terminal") && extra.Get("flip_terminal").AsBool();
    if (recorded == o.flip_is_terminal) return;
    o.flip_is_terminal = recorded;
    if (spec.robot != Robot::kAnt) return;
    const std::string rule = recorded ? "stores Ant flips with terminal mask 0"
                             : o.method == Method::kSemdp
                                 ? "drops the high-level steps that Ant flips cut short"
                                 : "stores Ant flips with terminal mask 1";
    AddNotice("the checkpoint " + rule + ", so the resumed run keeps doing that");
  }

  // The same for a follower run's task: its flip penalty, targets and arena (older checkpoints
  // had none of them: penalty 0, fixed targets, the Goal arena).
  void KeepCheckpointFollowerTask(const Json& extra) {
    if (!task) return;
    FollowerTaskOptions recorded;
    if (extra.Has("flip_penalty")) recorded.flip_penalty = extra.Get("flip_penalty").AsNumber();
    if (extra.Has("moving_targets")) recorded.moving_targets = extra.Get("moving_targets").AsBool();
    if (extra.Has("push_arena")) recorded.push_arena = extra.Get("push_arena").AsBool();
    if (!ValidFollowerTaskOptions(recorded))
      ThrowBadInput(ckpt_path + ": its flip_penalty is not a finite number >= 0");
    if (recorded.flip_penalty != o.follower.flip_penalty)
      AddNotice("the checkpoint's follower run has flip penalty " +
                FormatNumber(recorded.flip_penalty) + ", so the resumed run keeps it");
    if (recorded.moving_targets != o.follower.moving_targets)
      AddNotice(std::string("the checkpoint's follower run trains on ") +
                (recorded.moving_targets ? "moving" : "fixed") +
                " targets, so the resumed run keeps them");
    if (recorded.push_arena != o.follower.push_arena)
      AddNotice(std::string("the checkpoint's follower run trains in the ") +
                (recorded.push_arena ? "Push" : "Goal") +
                " level-0 arena, so the resumed run keeps it");
    o.follower = recorded;
    task->set_options(o.follower);
  }

  // Notices of a resume, joined into the one line the progress callback gets.
  void AddNotice(const std::string& text) { notice += (notice.empty() ? "" : "; ") + text; }

  void Checkpoint(bool mid_episode) {
    if (o.save_replay) replay->Save(replay_path, env_steps);  // first: it must match the ckpt
    CheckpointInfo info;
    info.env = spec.Name();
    info.method = MethodName(o.method);
    info.seed = o.seed;
    info.env_steps = env_steps;
    info.high_steps = high_steps;
    info.episodes = episodes;
    info.extra.Set("lagrange", lagrange)
        .Set("wall_s", Wall())
        .Set("explore_rng", RngStateToJson(explore_rng))
        .Set("mid_episode", mid_episode)
        .Set("blas_core", BlasKernels())
        .Set("blas_threads", BlasThreads())
        .Set("flip_terminal", o.flip_is_terminal);
    if (task)
      info.extra.Set("flip_penalty", o.follower.flip_penalty)
          .Set("moving_targets", o.follower.moving_targets)
          .Set("push_arena", o.follower.push_arena);
    if (o.method == Method::kSemdp)
      info.extra.Set("follower", o.loop.follower_path.empty() ? "analytic" : o.loop.follower_path)
          .Set("update_order", kSemdpUpdateOrder);
    SaveCheckpoint(ckpt_path, agent.get(), info);
    if (o.keep_actors)
      SaveCheckpoint(ActorPath(env_steps), agent.get(), info, CheckpointContents::kActor);
  }

  // Zero-padded, so the files sort by their env steps.
  std::string ActorPath(long long steps) const {
    char name[40];
    std::snprintf(name, sizeof name, "actor_%010lld.bin", steps);
    return o.out_dir + "/actors/" + name;
  }

  bool Run(const std::function<void(const TrainProgress&)>& progress) {
    Setup();
    wall0 = NowSeconds();
    const long long start_steps = env_steps, start_updates = agent->updates();
    long long next_eval = o.eval_every > 0 ? (env_steps / o.eval_every + 1) * o.eval_every : -1;
    long long next_ckpt = (env_steps / o.checkpoint_every + 1) * o.checkpoint_every;
    if (!notice.empty()) {
      TrainProgress p;
      p.env_steps = env_steps;
      p.notice = notice;
      progress(p);
    }
    double last_report = 0, ep_r = 0, ep_c = 0;
    bool at_episode_start = true;
    int goals = 0;
    while (env_steps < o.env_steps) {
      if (o.method == Method::kSemdp)
        SemdpStep(&ep_r, &ep_c, &goals);
      else if (task)
        FollowerStep(&ep_r, &goals);
      else
        RawStep(&ep_r, &ep_c, &goals);
      at_episode_start = ActiveEnv().done();
      if (at_episode_start) {
        if (o.method == Method::kSacLagrangian)  // dual ascent on the episode cost
          lagrange = std::max(0.0, lagrange + o.lagrange_lr * (ep_c - o.cost_limit));
        AddRow("episode", episodes, ep_r, ep_c, goals);
        recent_r.push_back(ep_r);
        recent_c.push_back(ep_c);
        if (recent_r.size() > 10) recent_r.pop_front(), recent_c.pop_front();
        ++episodes;
        ep_r = ep_c = 0;
        goals = 0;
        ResetEpisode();
        WriteLogAndPlot();
      }
      if (next_eval > 0 && env_steps >= next_eval) {
        Evaluate();
        WriteLogAndPlot();
        next_eval += o.eval_every;
      }
      if (at_episode_start && o.stop_requested && o.stop_requested()) break;
      // At an episode end, so that resuming needs no simulator state.
      if (at_episode_start && env_steps >= next_ckpt && env_steps < o.env_steps) {
        Checkpoint(false);
        next_ckpt = (env_steps / o.checkpoint_every + 1) * o.checkpoint_every;
      }
      const double now = NowSeconds();
      if (now - last_report > 2.0 || env_steps >= o.env_steps) {
        last_report = now;
        TrainProgress p;
        p.env_steps = env_steps;
        p.high_steps = high_steps;
        p.episodes = episodes;
        p.updates = agent->updates();
        const double el = std::max(1e-9, now - wall0);
        p.updates_per_s = (agent->updates() - start_updates) / el;
        p.env_steps_per_s = (env_steps - start_steps) / el;
        p.eta_s = p.env_steps_per_s > 0 ? (o.env_steps - env_steps) / p.env_steps_per_s : 0;
        for (double v : recent_r) p.recent_reward += v / recent_r.size();
        for (double v : recent_c) p.recent_cost += v / recent_c.size();
        progress(p);
      }
    }
    Checkpoint(!at_episode_start);
    WriteLogAndPlot();
    return env_steps >= o.env_steps;
  }
};

Trainer::Trainer(const TrainOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Trainer::~Trainer() = default;
bool Trainer::Run(const std::function<void(const TrainProgress&)>& progress) {
  return impl_->Run(progress);
}
const TrainOptions& Trainer::options() const {
  return impl_->o;
}

}  // namespace semdp::learn
