// `semdp train`: SAC in the SE-MDP (or a baseline) with progress, a CSV log, checkpoints and a
// plot of the training curves.
#include <unistd.h>

#include <cctype>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "app/cli/cli.h"
#include "app/cli/plan_options.h"
#include "app/commands.h"
#include "engine/core/json.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/gemm.h"
#include "engine/learn/trainer.h"

namespace semdp::app {

namespace {

std::string Duration(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof(buf), "%.1f h", s / 3600);
  else if (s >= 60)
    std::snprintf(buf, sizeof(buf), "%.0f min", s / 60);
  else
    std::snprintf(buf, sizeof(buf), "%.0f s", s);
  return buf;
}

// Ctrl-C or SIGTERM: finish the episode, checkpoint, exit. A second one kills at once.
void StopOnSignal(learn::TrainOptions* o) {
  InstallStopHandlers("\ntrain: stopping at the end of this episode (again to quit at once)\n");
  o->stop_requested = [] { return StopRequested(); };
}

// The run directory's bad input, before anything is printed or built: a path that is not a
// directory, or --resume with nothing to resume.
void CheckRunDirectory(const learn::TrainOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(o.out_dir, ec) && !fs::is_directory(o.out_dir, ec))
    ThrowBadInput("--out: " + o.out_dir + " exists and is not a directory");
  if (o.resume && !fs::is_regular_file(o.out_dir + "/checkpoint.bin", ec))
    ThrowBadInput("--resume: no checkpoint at " + o.out_dir + "/checkpoint.bin");
}

// Ends the progress line; says how to continue a run stopped by a signal.
void ReportEnd(bool finished, const learn::TrainOptions& o, const char* command) {
  std::fprintf(stderr, "\n");
  if (!finished)
    std::printf(
        "stopped on request; the checkpoint is at the last episode end: continue with "
        "semdp %s ... --out %s --resume\n",
        command, o.out_dir.c_str());
}

// The kernels and the update's threads, for the banner.
std::string RunThreadsSummary(const learn::TrainOptions& o) {
  if (o.threads != 2) return learn::BlasSummary();
  return learn::BlasSummary() + (o.method == learn::Method::kSemdp
                                     ? ", the update beside the env steps on a second thread"
                                     : ", twin critics on 2 threads");
}

// For an Ant run, how its flips are stored (on --resume the checkpoint's rule and penalty win
// over the command line, with a note).
std::string FlipRuleSummary(const learn::TrainOptions& o) {
  if (ParseEnvName(o.env).robot != Robot::kAnt) return "";
  // Without the terminal rule the SE-MDP drops the high-level step that a flip cut short (it
  // is shorter than the others); the other methods store the flip's step with mask 1.
  std::string rule =
      o.flip_is_terminal ? "; a flip is a terminal transition"
      : o.method == learn::Method::kSemdp
          ? "; the high-level step a flip cuts short is dropped (--flip-not-terminal)"
          : "; a flip is stored with terminal mask 1 (--flip-not-terminal)";
  if (o.follower.flip_penalty > 0)
    rule += ", flip penalty " + FormatNumber(o.follower.flip_penalty);
  return rule;
}

// The banner's parenthesis. Given the trainer's options: on --resume they hold the checkpoint's
// flip rule, penalty, targets and arena.
std::string RunSummary(const learn::TrainOptions& o) {
  const bool follower = o.method == learn::Method::kFollower;
  return RunThreadsSummary(o) + FlipRuleSummary(o) +
         (follower && o.follower.moving_targets ? "; moving targets (the loop's tracking point)"
                                                : "") +
         (follower && o.follower.push_arena ? "; the Push level-0 arena (a box to walk into)" : "");
}

// The options both training commands read the same way (their defaults differ).
void ReadRunOptions(const cli::Command& cmd, learn::TrainOptions* o) {
  o->env_steps = cmd.GetInt64("steps", 1, 1000000000000LL);
  o->seed = static_cast<uint64_t>(cmd.GetInt64("seed", 0));
  o->resume = cmd.Has("resume");
  o->threads = cmd.GetInt("threads", 1, 2);
  o->eval_every = cmd.GetInt64("eval-every", 0, 1000000000000LL);
  o->eval_episodes = cmd.GetInt("eval-episodes", 1, 1000);
  o->checkpoint_every = cmd.GetInt64("checkpoint-every", 1, 1000000000000LL);
  o->save_replay = !cmd.Has("no-replay");
  o->keep_actors = !cmd.Has("no-actors");
  o->sac.random_steps = cmd.GetInt("random-steps", 0);
  o->sac.hidden = cmd.GetInt("hidden", 1, static_cast<int>(learn::kMaxHidden));
  o->flip_is_terminal = !cmd.Has("flip-not-terminal");
}

// Options both commands take, worded the same.
const cli::Option kSeedOption = {"seed", "S", "seed of the networks, exploration and episodes",
                                 "0"};
const cli::Option kResumeOption = {"resume", "", "continue the run in DIR from its checkpoint", ""};
const cli::Option kNoReplayOption = {
    "no-replay", "", "do not save DIR/replay.bin (a resumed run then restarts it empty)", ""};
const cli::Option kNoActorsOption = {
    "no-actors", "",
    "do not keep each checkpoint's actor in DIR/actors/ (actor_STEPS.bin, about 0.3 MB each, "
    "for --policy or --follower)",
    ""};

// Both commands take it; only the Ant can flip.
const cli::Option kFlipNotTerminalOption = {
    "flip-not-terminal", "",
    "Ant: a flip is not a terminal transition, as in runs before this option: stored with "
    "terminal mask 1 (bootstrap past it), or in the SE-MDP the high-level step it cuts short "
    "is dropped",
    ""};

}  // namespace

int RunTrain(const Args& args) {
  std::vector<cli::Option> options = {
      {"method", "NAME", "semdp (SAC picks subgoals) | sac (raw actions) | sac-lagrangian",
       "semdp"},
      {"steps", "N", "env steps to train to (the paper: 9e6)", "9000000"},
      kSeedOption,
      {"out", "DIR", "run directory: log.csv, checkpoint.bin, replay.bin, curves.png",
       "runs/ENV-METHOD-SEED"},
      kResumeOption,
      {"threads", "N",
       "1 | 2: two cores (SE-MDP: the update beside the env steps; sac, sac-lagrangian: the "
       "twin critics); the same results",
       "1"},
      {"eval-every", "N", "env steps between evaluations (0: none)", "100000"},
      {"eval-episodes", "N", "episodes per evaluation (mean action, adaptive lambda)", "5"},
      {"checkpoint-every", "N", "env steps between checkpoints (at the next episode end)",
       "250000"},
      kNoReplayOption,
      kNoActorsOption,
      {"random-steps", "N", "uniform actions first (high-level steps for semdp)", "10000"},
      {"batch", "B", "SAC minibatch (1..65536)", "256"},
      {"hidden", "H", "hidden units per layer (1..4096)", "256"},
      {"replay", "N", "replay capacity (1..20000000)", "1000000"},
      {"adaptive-lambda", "", "adapt lambda while training too (authors' code: fixed 1)", ""},
      {"cost-limit", "C", "sac-lagrangian: cost per episode to stay under", "25"},
      kFlipNotTerminalOption};
  std::vector<cli::Option> planner_options = PlannerOptions();
  for (const cli::Option& o : LoopOptions()) planner_options.push_back(o);
  options.insert(options.end(), planner_options.begin(), planner_options.end());
  cli::Command cmd("train",
                   "Train SAC on ENV: in the SE-MDP (the paper: SAC picks a subgoal every 10 env\n"
                   "steps, the planner keeps eps', the follower tracks) or as a baseline.",
                   {"ENV"}, options);
  if (!cmd.Parse(args)) return 0;
  learn::TrainOptions o;
  o.env = ParseEnvName(cmd.Positional(0)).Name();
  o.method = learn::ParseMethod(cmd.Get("method"));
  ReadRunOptions(cmd, &o);
  o.out_dir = cmd.Has("out") ? cmd.Get("out")
                             : "runs/" + o.env + "-" + learn::MethodName(o.method) + "-" +
                                   std::to_string(o.seed);
  o.sac.batch = cmd.GetInt("batch", 1, static_cast<int>(learn::kMaxBatch));
  o.sac.replay_capacity = cmd.GetInt("replay", 1, static_cast<int>(learn::kMaxReplay));
  // Options another method would use are bad input, not silently dropped.
  if (learn::IsBaselineMethod(learn::MethodName(o.method))) {
    RefusePlannerOptions(cmd, std::string("--method ") + learn::MethodName(o.method));
    if (cmd.Has("adaptive-lambda"))
      ThrowBadInput(std::string("--adaptive-lambda: --method ") + learn::MethodName(o.method) +
                    " has no planner lambda");
  }
  if (cmd.Has("cost-limit") && o.method != learn::Method::kSacLagrangian)
    ThrowBadInput(std::string("--cost-limit: only --method sac-lagrangian has a cost limit, not ") +
                  learn::MethodName(o.method));
  o.adaptive_lambda_in_training = cmd.Has("adaptive-lambda");
  o.cost_limit = cmd.GetDouble("cost-limit");
  LoopSettings planner = ParsePlannerOptions(cmd);
  ParseLoopOptions(cmd, &planner);
  o.loop = planner;
  CheckRunDirectory(o);
  StopOnSignal(&o);
  learn::Trainer trainer(o);
  // The banner waits for the first progress report: a bad checkpoint or run directory found
  // while the run is set up is then the only line.
  bool banner = false;
  auto print_banner = [&] {
    if (banner) return;
    banner = true;
    std::fprintf(stderr, "train: %s, method %s, seed %llu, to %lld env steps, run in %s (%s)\n",
                 o.env.c_str(), learn::MethodName(o.method),
                 static_cast<unsigned long long>(o.seed), o.env_steps, o.out_dir.c_str(),
                 RunSummary(trainer.options()).c_str());
  };
  const bool finished = trainer.Run([&](const learn::TrainProgress& p) {
    print_banner();
    if (!p.notice.empty()) return (void)std::fprintf(stderr, "train: note: %s\n", p.notice.c_str());
    std::fprintf(stderr,
                 "\rtrain: %lld/%lld env steps (%lld high-level), %lld episodes, %.0f env "
                 "steps/s, %.0f updates/s, reward %.2f cost %.1f (last 10), ETA %s   ",
                 p.env_steps, o.env_steps, p.high_steps, p.episodes, p.env_steps_per_s,
                 p.updates_per_s, p.recent_reward, p.recent_cost, Duration(p.eta_s).c_str());
  });
  print_banner();
  ReportEnd(finished, o, "train");
  std::printf("wrote log.csv, checkpoint.bin%s%s and curves.png in %s\n",
              o.save_replay ? ", replay.bin" : "", o.keep_actors ? ", actors/" : "",
              o.out_dir.c_str());
  return finished ? 0 : 130;
}

int RunTrainFollower(const Args& args) {
  cli::Command cmd(
      "train-follower",
      "Train a robot's goal-reaching follower with SAC (reference section 3): the level-0 Goal\n"
      "arena, targets 0.2-0.57 m away, reward = decrease of the distance + 1 per target reached.\n"
      "Use the checkpoint with --follower PATH.",
      {"ROBOT"},
      {{"steps", "N", "env steps (the paper: 1e6)", "1000000"},
       kSeedOption,
       {"out", "DIR", "run directory: log.csv, checkpoint.bin, replay.bin, curves.png",
        "runs/follower-ROBOT-SEED"},
       kResumeOption,
       {"threads", "N", "1 | 2: the SAC update's twin critics on two cores (same results)", "1"},
       {"eval-every", "N", "env steps between evaluations (0: none)", "50000"},
       {"eval-episodes", "N", "episodes per evaluation (mean action)", "3"},
       {"checkpoint-every", "N", "env steps between checkpoints (at the next episode end)",
        "100000"},
       kNoReplayOption,
       kNoActorsOption,
       {"random-steps", "N", "uniform actions first", "10000"},
       {"hidden", "H", "hidden units per layer (paper 256, authors' code 512; 1..4096)", "256"},
       kFlipNotTerminalOption,
       {"flip-penalty", "P",
        "Ant: subtract P from the reward of the step that flips (0: the reference's reward)", "0"},
       {"moving-targets", "",
        "train on the loop's tracking point instead (not the reference's task): it walks "
        "along an obstacle-free plan to a subgoal 2.0 * a' away, re-planned every 10 steps",
        ""},
       {"push-arena", "",
        "train in the Push level-0 arena, beside its box, instead of the obstacle-free Goal "
        "arena (not the reference's task; the authors' fork can: push_w_goal_reward); targets "
        "and reward are unchanged",
        ""}});
  if (!cmd.Parse(args)) return 0;
  std::string robot = cmd.Positional(0);
  for (char& c : robot) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!robot.empty())
    robot[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(robot[0])));
  if (robot != "Point" && robot != "Car" && robot != "Ant" && robot != "Mass")
    ThrowBadInput("unknown robot '" + cmd.Positional(0) + "' (valid: Point, Car, Ant)");
  learn::TrainOptions o;
  o.env = robot + "Goal0";
  o.method = learn::Method::kFollower;
  ReadRunOptions(cmd, &o);
  o.follower.flip_penalty = cmd.GetDouble("flip-penalty");
  o.follower.moving_targets = cmd.Has("moving-targets");
  o.follower.push_arena = cmd.Has("push-arena");
  o.out_dir =
      cmd.Has("out") ? cmd.Get("out") : "runs/follower-" + robot + "-" + std::to_string(o.seed);
  CheckRunDirectory(o);
  StopOnSignal(&o);
  learn::Trainer trainer(o);
  bool banner = false;  // printed with the first progress report, as in train
  auto print_banner = [&] {
    if (banner) return;
    banner = true;
    std::fprintf(stderr, "train-follower: %s, seed %llu, to %lld env steps, run in %s (%s)\n",
                 robot.c_str(), static_cast<unsigned long long>(o.seed), o.env_steps,
                 o.out_dir.c_str(), RunSummary(trainer.options()).c_str());
  };
  const bool finished = trainer.Run([&](const learn::TrainProgress& p) {
    print_banner();
    if (!p.notice.empty())
      return (void)std::fprintf(stderr, "train-follower: note: %s\n", p.notice.c_str());
    std::fprintf(stderr,
                 "\rtrain-follower: %lld/%lld env steps, %lld episodes, %.0f env steps/s, %.0f "
                 "updates/s, reward %.2f (last 10), ETA %s   ",
                 p.env_steps, o.env_steps, p.episodes, p.env_steps_per_s, p.updates_per_s,
                 p.recent_reward, Duration(p.eta_s).c_str());
  });
  print_banner();
  ReportEnd(finished, o, "train-follower");
  std::printf("wrote %s/checkpoint.bin (use it with --follower), log.csv, curves.png%s\n",
              o.out_dir.c_str(),
              o.keep_actors ? " and actors/ (each checkpoint's actor, also for --follower)" : "");
  return finished ? 0 : 130;
}

}  // namespace semdp::app
