// `semdp eval`: run the SE-MDP loop for whole episodes and report reward, cost, success and
// planner time (reference section 6 metrics).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/cli.h"
#include "app/cli/plan_options.h"
#include "app/commands.h"
#include "engine/core/clock.h"
#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/json.h"
#include "engine/core/line_plot.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/kept_actors.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/trainer.h"
#include "engine/loop/semdp_runner.h"

namespace semdp::app {
namespace {

using learn::MeanStd;

// Which episodes were run: all a baseline's results need (it has no planner or follower).
Json EpisodeSettingsJson(const cli::Command& cmd) {
  Json j = Json::Object();
  return j.Set("seed", cmd.GetInt64("seed", 0)).Set("single_goal", cmd.Has("single-goal"));
}

// What the SE-MDP episodes were run with, for the JSON results (enough to run them again); a
// sweep's eps' are in its rows.
Json RunSettingsJson(const cli::Command& cmd, const LoopSettings& c, bool with_eps = true) {
  const PlannerSettings& p = c.planner;
  Json j = EpisodeSettingsJson(cmd);
  j.Set("solver", SolverName(c.solver));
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

// The folder --out names, made (with any missing parents) before the first episode, so that an
// unwritable place fails before minutes of work. Checks that need the folder's name (--resume's
// JSON) or the policy (its arena, its recorded follower) come after it and may still fail; the
// folders made here are then removed again if nothing was written into them, so bad input, a
// failure or a signal never leaves an empty folder behind.
class OutFolder {
 public:
  explicit OutFolder(const std::string& dir) : dir_(dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path p = fs::path(dir).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();  // "out/" names "out"
    for (; !p.empty(); p = p.parent_path()) {
      if (fs::exists(p, ec) || ec) break;  // there already (or unknown): never ours to remove
      made_.push_back(p);
    }
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) ThrowBadInput("--out: cannot make directory '" + dir + "'");
  }
  ~OutFolder() {
    std::error_code ec;
    for (const std::filesystem::path& p : made_) {  // deepest first
      if (!std::filesystem::is_empty(p, ec) || ec) break;
      std::filesystem::remove(p, ec);
    }
  }
  OutFolder(const OutFolder&) = delete;
  OutFolder& operator=(const OutFolder&) = delete;
  const std::string& path() const { return dir_; }

 private:
  std::string dir_;
  std::vector<std::filesystem::path> made_;  // the folders this made, deepest first
};

// A row's line in eps_sweep.csv; throws semdp::Error (bad input) when the row lacks a field.
std::string EpsSweepCsvLine(const Json& row) {
  auto num = [&](const char* key) { return row.Get(key).AsNumber(); };
  char line[256];
  std::snprintf(line, sizeof line, "%.3f,%zu,%.6f,%.6f,%.6f,%.6f,%.4f\n", num("eps_m"),
                row.Get("rewards").AsArray().size(), num("reward_mean"), num("reward_std"),
                num("cost_mean"), num("cost_std"), num("success_rate"));
  return line;
}

// A row's line in checkpoint_evals.csv; throws semdp::Error (bad input) when it lacks a field.
std::string CheckpointCsvLine(const Json& row) {
  auto num = [&](const char* key) { return row.Get(key).AsNumber(); };
  char line[320];
  std::snprintf(line, sizeof line, "%.0f,%zu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.0f,%s\n",
                num("env_steps"), row.Get("rewards").AsArray().size(), num("reward_mean"),
                num("reward_std"), num("reward_se"), num("cost_mean"), num("cost_std"),
                num("cost_se"), num("success_rate"), num("flipped_episodes"),
                std::filesystem::path(row.Get("policy").AsString()).filename().c_str());
  return line;
}

// --resume: the rows `json_path` holds, if it was run as `head` says (the same keys) and each row
// has what `check_row` reads, else bad input, before any episode is run.
template <typename CheckRow>
std::vector<Json> ResumedRows(const std::string& json_path, const Json& head,
                              std::initializer_list<const char*> keys, const char* rows_key,
                              CheckRow check_row) {
  if (!std::filesystem::exists(json_path))
    ThrowBadInput("--resume: no " + json_path + " to continue");
  const std::string text = ReadUserFile(json_path);
  Json before;
  std::vector<Json> rows;
  size_t row = 0;  // 1 + the index of the row being checked
  try {
    before = Json::Parse(text);
    for (const char* key : keys) before.Get(key);
    rows = before.Get(rows_key).AsArray();
    for (row = 1; row <= rows.size(); ++row) check_row(rows[row - 1]);
  } catch (const Error& e) {
    ThrowBadInput("--resume: " + json_path + ": " +
                  (row > 0 ? std::string(rows_key) + "[" + std::to_string(row - 1) + "]: " : "") +
                  e.what());
  }
  for (const char* key : keys)
    if (before.Get(key).Dump() != head.Get(key).Dump())
      ThrowBadInput("--resume: " + json_path + " was run with other " + key + " (" +
                    before.Get(key).Dump() + "); start a new --out");
  return rows;
}

// OUT/eps_sweep.json (`head` with the rows), .csv (a row per eps') and .png (reward against cost
// with eps' labels, then reward and cost against eps'), all atomically. Returns the JSON written.
Json WriteEpsSweep(const std::string& dir, const EnvSpec& spec, Json head,
                   const std::vector<Json>& rows) {
  std::ostringstream csv;
  csv << "eps_m,episodes,reward_mean,reward_std,cost_mean,cost_std,success_rate\n";
  PlotSeries reward, cost;
  reward.label = "reward (mean per episode)";
  cost.label = "cost (mean per episode)";
  cost.rgb[0] = 200, cost.rgb[1] = 60, cost.rgb[2] = 40;
  reward.dots = cost.dots = true;
  // As the paper's Fig. 7: reward against cost, each point labelled with its eps'; then each
  // against eps'.
  PlotSeries trade;
  trade.label = spec.Name() + ", " +
                std::filesystem::path(head.Get("policy").AsString()).filename().string() +
                " at the eps' (m) beside each point";
  trade.line = false;
  trade.dots = true;
  Json array = Json::Array();
  for (const Json& row : rows) {
    array.Push(row);
    auto num = [&](const char* key) { return row.Get(key).AsNumber(); };
    const double eps = num("eps_m");
    csv << EpsSweepCsvLine(row);
    reward.x.push_back(eps), reward.y.push_back(num("reward_mean"));
    cost.x.push_back(eps), cost.y.push_back(num("cost_mean"));
    trade.x.push_back(num("cost_mean")), trade.y.push_back(num("reward_mean"));
    char label[16];
    std::snprintf(label, sizeof label, "%g", eps);
    trade.point_labels.push_back(label);
  }
  head.Set("sweep", array);
  WriteFileAtomic(dir + "/eps_sweep.json", head.Dump() + "\n");
  WriteFileAtomic(dir + "/eps_sweep.csv", csv.str());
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
  return head;
}

// --eps-sweep: the same episodes at each eps' (the paper's Fig. 7 trade-off), a table on
// stdout (or JSON) and OUT/eps_sweep.json, .csv and .png. All three are rewritten after each
// eps', so a stopped sweep keeps the eps' it has done, and --resume evaluates only the eps'
// that the JSON does not hold yet (with the same policy, follower, episodes and settings) and
// keeps the rest.
template <typename Evaluate>
int EpsSweep(const cli::Command& cmd, const EnvSpec& spec, const std::string& policy,
             const Json* header, LoopSettings choice, const std::vector<double>& sweep,
             Evaluate evaluate) {
  const OutFolder out(cmd.Get("out"));
  const std::string& dir = out.path();
  Json head = Json::Object();
  head.Set("env", spec.Name())
      .Set("policy", policy)
      .Set("follower", learn::FollowerNameFor(spec.robot, learn::PolicyMethodOf(header),
                                              choice.follower_path, AssetPath("policies")))
      .Set("episodes", cmd.GetInt("episodes", 1, 100000))
      .Set("settings", RunSettingsJson(cmd, choice, false));
  std::vector<Json> done;
  // The eps' to run: LIST in its order; with --resume also those the JSON holds beyond LIST, all
  // in increasing eps', so that a resumed sweep extends its curve and loses no row.
  std::vector<double> all = sweep;
  if (cmd.Has("resume")) {
    done = ResumedRows(dir + "/eps_sweep.json", head,
                       {"env", "policy", "follower", "episodes", "settings"}, "sweep",
                       [](const Json& r) {
                         EpsSweepCsvLine(r);
                         r.Get("flipped_episodes").AsNumber();  // the text report's
                       });
    for (const Json& r : done) all.push_back(r.Get("eps_m").AsNumber());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
  }
  std::vector<Json> rows;
  Json written;  // the last eps_sweep.json
  for (double eps : all) {
    const Json* have = nullptr;
    for (const Json& r : done)
      if (r.Get("eps_m").AsNumber() == eps) have = &r;
    Json row = Json::Object();
    if (have != nullptr) {
      row = *have;
    } else {
      choice.eps_m = eps;
      const EvalStats st = evaluate(choice, policy, header, "");
      row.Set("eps_m", eps);
      SetSummary(Summarize(st), &row);
      row.Set("rewards", Json(st.rewards)).Set("costs", Json(st.costs));
    }
    rows.push_back(row);
    written = WriteEpsSweep(dir, spec, head, rows);
    if (!cmd.Has("json")) {
      auto num = [&](const char* key) { return row.Get(key).AsNumber(); };
      std::printf("eps' %g m  reward %.3f +- %.3f  cost %.2f +- %.2f  success %.0f%%", eps,
                  num("reward_mean"), num("reward_std"), num("cost_mean"), num("cost_std"),
                  100 * num("success_rate"));
      if (spec.robot == Robot::kAnt) std::printf("  ended by a flip %.0f", num("flipped_episodes"));
      std::printf("%s\n", have != nullptr ? "  (kept from before)" : "");
      std::fflush(stdout);
    }
  }
  if (cmd.Has("json")) {
    std::printf("%s\n", written.Dump().c_str());
  } else {
    std::printf("wrote %s/eps_sweep.json, .csv and .png\n", dir.c_str());
  }
  return 0;
}

// A mean and its band of +- one standard error, as three plot series filled point by point.
struct BandSeries {
  PlotSeries mean, lo, hi;
  // A dotted mean line in `mean_rgb` between band lines in `band_rgb`, labelled for the legend.
  BandSeries(std::array<unsigned char, 3> mean_rgb, std::array<unsigned char, 3> band_rgb) {
    mean.label = "mean per episode";
    lo.label = "+- one standard error";
    mean.dots = true;
    for (int k = 0; k < 3; ++k) {
      mean.rgb[k] = mean_rgb[k];
      lo.rgb[k] = hi.rgb[k] = band_rgb[k];
    }
  }
  void Add(double x, double mean_y, double se) {
    mean.x.push_back(x), mean.y.push_back(mean_y);
    lo.x.push_back(x), lo.y.push_back(mean_y - se);
    hi.x.push_back(x), hi.y.push_back(mean_y + se);
  }
};

// OUT/checkpoint_evals.json (`head` with the rows), .csv (a row per actor) and .png (reward and
// cost against env steps, each +- one standard error), all atomically. Returns the JSON written.
Json WriteCheckpointEvals(const std::string& dir, const EnvSpec& spec, const std::string& run,
                          Json head, const std::vector<Json>& rows) {
  std::ostringstream csv;
  csv << "env_steps,episodes,reward_mean,reward_std,reward_se,cost_mean,cost_std,cost_se,"
         "success_rate,flipped_episodes,actor\n";
  BandSeries reward({40, 90, 200}, {150, 175, 230}), cost({200, 60, 40}, {235, 165, 150});
  Json array = Json::Array();
  for (const Json& row : rows) {
    array.Push(row);
    auto num = [&](const char* key) { return row.Get(key).AsNumber(); };
    csv << CheckpointCsvLine(row);
    reward.Add(num("env_steps"), num("reward_mean"), num("reward_se"));
    cost.Add(num("env_steps"), num("cost_mean"), num("cost_se"));
  }
  head.Set("rows", array);
  WriteFileAtomic(dir + "/checkpoint_evals.json", head.Dump() + "\n");
  WriteFileAtomic(dir + "/checkpoint_evals.csv", csv.str());
  PlotPanel rp, cp;
  const std::string each =
      std::to_string(static_cast<long long>(head.Get("episodes").AsNumber())) + " episodes each";
  rp.title = spec.Name() + " reward, " + each;
  rp.x_label = "env steps of training: the actors in " + run;
  rp.series = {reward.lo, reward.hi, reward.mean};
  cp.title = spec.Name() + " cost";
  cp.x_label = rp.x_label;
  cp.series = {cost.lo, cost.hi, cost.mean};
  WritePlotPng(dir + "/checkpoint_evals.png", {rp, cp});
  return head;
}

// --checkpoints DIR: the same episodes for each actor a training run kept (all, or one per
// --every env steps), each with the follower it records unless --follower is given: the
// evaluation in Table IV's protocol across training, where the run's curves show its training
// episodes. A table on stdout (or JSON). OUT/checkpoint_evals.json, .csv and .png are rewritten
// after each actor, so a stopped evaluation keeps what it has, and --resume evaluates only the
// actors that the JSON does not hold yet (with the same episodes, settings and follower).
template <typename Evaluate>
int CheckpointSweep(const cli::Command& cmd, const EnvSpec& spec, const LoopSettings& base,
                    const std::vector<learn::KeptActor>& actors, Evaluate evaluate) {
  const OutFolder out(cmd.Has("out") ? cmd.Get("out") : cmd.Get("checkpoints"));
  const std::string& dir = out.path();
  const std::string json_path = dir + "/checkpoint_evals.json";
  const int episodes = cmd.GetInt("episodes", 1, 100000);
  Json head = Json::Object();
  head.Set("env", spec.Name())
      .Set("checkpoints", cmd.Get("checkpoints"))
      .Set("every", static_cast<double>(cmd.GetInt64("every", 0)))
      .Set("episodes", episodes)
      .Set("settings", learn::IsSemdpMethod(actors[0].method) ? RunSettingsJson(cmd, base)
                                                              : EpisodeSettingsJson(cmd));
  // --resume: the rows already there, by actor file, if they were run as these would be.
  std::vector<Json> done;
  if (cmd.Has("resume"))
    done = ResumedRows(json_path, head, {"env", "episodes", "settings"}, "rows", [](const Json& r) {
      CheckpointCsvLine(r);
      r.Get("follower").AsString();  // compared below
    });
  const bool explicit_follower = !base.follower_path.empty();
  const std::string run = std::filesystem::path(cmd.Get("checkpoints")).lexically_normal().string();
  std::vector<Json> rows;
  Json written;  // the last checkpoint_evals.json
  for (size_t i = 0; i < actors.size(); ++i) {
    const learn::KeptActor& a = actors[i];
    LoopSettings c = base;
    // An explicit --follower: noted once against the first actor's record, then used for all.
    if (!explicit_follower || i == 0) UseCheckpointFollower(a.path, a.header, &c);
    if (i == 0) NoteOtherPhysics(a.path, a.header);
    const std::string follower =
        learn::FollowerNameFor(spec.robot, a.method, c.follower_path, AssetPath("policies"));
    const Json* have = nullptr;
    for (const Json& r : done)
      if (r.Get("policy").AsString() == a.path) have = &r;
    if (have != nullptr && have->Get("follower").AsString() != follower)
      ThrowBadInput("--resume: " + a.path + " was evaluated with follower " +
                    have->Get("follower").AsString() + ", now " + follower + "; start a new --out");
    Json row = Json::Object();
    if (have != nullptr) {
      row = *have;
    } else {
      char tag[96];
      std::snprintf(tag, sizeof tag, "actor %zu/%zu at %lld env steps, ", i + 1, actors.size(),
                    a.env_steps);
      const EvalStats st = evaluate(c, a.path, &a.header, tag);
      row.Set("policy", a.path).Set("env_steps", static_cast<double>(a.env_steps));
      SetSummary(Summarize(st), &row);
      row.Set("follower", follower).Set("rewards", Json(st.rewards)).Set("costs", Json(st.costs));
    }
    rows.push_back(row);
    written = WriteCheckpointEvals(dir, spec, run, head, rows);
    if (!cmd.Has("json")) {
      std::printf(
          "%lld env steps  reward %.3f +- %.3f (standard error %.3f)  cost %.2f +- %.2f  "
          "success %.0f%%",
          a.env_steps, row.Get("reward_mean").AsNumber(), row.Get("reward_std").AsNumber(),
          row.Get("reward_se").AsNumber(), row.Get("cost_mean").AsNumber(),
          row.Get("cost_std").AsNumber(), 100 * row.Get("success_rate").AsNumber());
      if (spec.robot == Robot::kAnt)
        std::printf("  ended by a flip %.0f", row.Get("flipped_episodes").AsNumber());
      std::printf("%s\n", have != nullptr ? "  (kept from before)" : "");
      std::fflush(stdout);
    }
  }
  if (cmd.Has("json")) {
    std::printf("%s\n", written.Dump().c_str());
  } else {
    std::printf("wrote %s/checkpoint_evals.json, .csv and .png\n", dir.c_str());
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
       "and write OUT/eps_sweep.json, .csv and .png (rewritten after each eps')",
       ""},
      {"checkpoints", "DIR",
       "evaluate each actor in DIR (a run's actors/ folder) on the same episodes and write "
       "OUT/checkpoint_evals.json, .csv and .png (reward and cost against env steps)",
       ""},
      {"every", "N",
       "with --checkpoints: the first actor at or past each multiple of N env steps, and the "
       "last (0: every actor)",
       "0"},
      {"resume", "",
       "with --checkpoints: keep the actors OUT/checkpoint_evals.json holds, evaluate the rest; "
       "with --eps-sweep: the same for the eps' of OUT/eps_sweep.json",
       ""},
      {"out", "DIR",
       "where --eps-sweep (default eps-sweep) or --checkpoints (default its DIR) writes its "
       "files",
       "eps-sweep"},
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
  // Ctrl-C or SIGTERM: stop once the episodes under way end (exit 130). What is done stays:
  // --checkpoints has written a row per actor evaluated (--resume goes on from there), and
  // --eps-sweep a row per eps'.
  // Installed first, so that a signal during the set-up is not lost.
  InstallStopHandlers(
      cmd.Has("checkpoints")
          ? "\neval: stopping after the episodes under way; the actors evaluated so far are kept "
            "(--resume goes on; again to quit at once)\n"
      : cmd.Has("eps-sweep")
          ? "\neval: stopping after the episodes under way; the eps' done so far are kept "
            "(--resume goes on; again to quit at once)\n"
          : "\neval: stopping after the episodes under way (again to quit at once)\n");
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
  const bool sweep_checkpoints = cmd.Has("checkpoints");
  std::vector<learn::KeptActor> actors;
  if (sweep_checkpoints) {
    if (cmd.Has("policy")) ThrowBadInput("--checkpoints and --policy: give one of them");
    if (cmd.Has("eps-sweep")) ThrowBadInput("--checkpoints and --eps-sweep: give one of them");
    const long long every = cmd.GetInt64("every", 0);
    actors = learn::ThinKeptActors(learn::ListKeptActors(cmd.Get("checkpoints")), every);
    const std::string env = actors[0].header.Get("env").AsString();
    if (env != spec.Name())
      ThrowBadInput("--checkpoints: the actors in '" + cmd.Get("checkpoints") + "' are " + env +
                    "'s, not " + spec.Name() + "'s");
    // One method for all of them (ListKeptActors).
    learn::RequireTrainedPolicy(actors[0].path, actors[0].header);
    if (learn::IsBaselineMethod(actors[0].method))
      RefusePlannerOptions(cmd, "a " + actors[0].method + " actor");
  } else if (cmd.Has("every")) {
    ThrowBadInput("--every needs --checkpoints");
  } else if (!cmd.Has("eps-sweep")) {
    // A plain eval writes no files: an --out given to it would be silently ignored.
    if (cmd.Has("resume")) ThrowBadInput("--resume needs --checkpoints or --eps-sweep");
    if (cmd.Has("out"))
      ThrowBadInput(
          "--out needs --checkpoints or --eps-sweep (a plain eval writes no files; "
          "--json prints its results as one JSON object)");
  }
  // The policy's checkpoint header, read once (for the physics note and the recorded follower
  // too); none for the built-in scripted and random subgoals, which drive the SE-MDP loop.
  std::optional<Json> header;
  if (checkpoint) {
    if (!std::filesystem::exists(policy_name))
      ThrowBadInput("--policy: no such checkpoint '" + policy_name + "' (or use scripted, random)");
    header = learn::ReadCheckpointHeader(policy_name);
    learn::RequireTrainedPolicy(policy_name, *header);
  }
  const Json* policy_header = header ? &*header : nullptr;
  const std::string method = learn::PolicyMethodOf(policy_header);
  // A baseline acts on the env's actions: no planner, no eps', no follower to set or report.
  const bool baseline = learn::IsBaselineMethod(method);
  if (header) {
    if (baseline) RefusePlannerOptions(cmd, "a " + method + " policy");
    NoteOtherPhysics(policy_name, *header);
    UseCheckpointFollower(policy_name, *header, &choice);
  }
  std::vector<double> sweep;
  if (cmd.Has("eps-sweep")) {
    sweep = cmd.GetDoubles("eps-sweep");
    for (double e : sweep)
      if (!(e > 0) || e > 5) ThrowBadInput("--eps-sweep: every eps' must be in (0, 5] m");
    // A baseline has no planner: every eps' would give the same episodes.
    if (baseline)
      ThrowBadInput("--eps-sweep: " + policy_name + " is a " + method +
                    " policy on raw actions, with no eps' to sweep");
  }

  // Episodes seed .. seed+episodes-1 of the loop with `policy` and `c`: a checkpoint with its
  // `header` (it may be a baseline's), or scripted or random (header null), which drive the
  // SE-MDP loop; `tag` starts the progress line's text, then the eps' of an SE-MDP policy.
  auto evaluate = [&](const LoopSettings& c, const std::string& policy, const Json* header,
                      const char* tag) {
    char eps[32] = "";
    if (learn::IsSemdpMethod(learn::PolicyMethodOf(header)))
      std::snprintf(eps, sizeof eps, "eps' %g, ", c.eps_m);
    EvalStats st;
    const double t0 = NowSeconds();
    auto report = [&](int e) {
      const double rate = (e + 1) / (NowSeconds() - t0);
      std::fprintf(stderr,
                   "\reval: %s%sepisode %d/%d, reward %.2f, cost %.0f, %.2f episodes/s, "
                   "ETA %.0f s ",
                   tag, eps, e + 1, episodes, st.rewards.back(), st.costs.back(), rate,
                   (episodes - e - 1) / rate);
    };
    // Each episode is counted and reported as it ends (a Car or Ant episode takes seconds).
    auto add = [&](int e, const learn::EvalEpisode& ep) {
      ThrowIfStopRequested();  // RunEpisodes then stops the other threads after their episode
      st.rewards.push_back(ep.reward);
      st.costs.push_back(ep.cost);
      st.successes += ep.success;
      st.steps.push_back(ep.steps);
      st.flipped += ep.flipped;
      st.plan_ms.insert(st.plan_ms.end(), ep.plan_ms.begin(), ep.plan_ms.end());
      report(e);
    };
    if (header != nullptr) {
      // A checkpoint: the mean action; the SE-MDP with adaptive lambda, or raw actions.
      learn::EvaluateCheckpoint(policy, *header, spec.Name(), episodes, seed,
                                env_options.single_goal, c, add, threads);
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
        loop->policy = MakeSubgoalPolicy(policy, seed);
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
  if (sweep_checkpoints) return CheckpointSweep(cmd, spec, choice, actors, evaluate);
  if (!sweep.empty())
    return EpsSweep(cmd, spec, policy_name, policy_header, choice, sweep, evaluate);

  const EvalStats st = evaluate(choice, policy_name, policy_header, "");
  const EvalSummary sum = Summarize(st);
  const double plan_med = Median(st.plan_ms);
  const std::string follower =
      learn::FollowerNameFor(spec.robot, method, choice.follower_path, AssetPath("policies"));
  if (cmd.Has("json")) {
    Json out = Json::Object();
    out.Set("env", spec.Name()).Set("policy", policy_name).Set("method", method);
    out.Set("episodes", episodes);
    SetSummary(sum, &out);
    out.Set("plan_ms_median", plan_med)
        .Set("follower", follower)
        .Set("settings", baseline ? EpisodeSettingsJson(cmd) : RunSettingsJson(cmd, choice))
        .Set("rewards", Json(st.rewards))
        .Set("costs", Json(st.costs))
        .Set("steps", Json(st.steps));
    std::printf("%s\n", out.Dump().c_str());
  } else {
    std::printf("%s, policy %s, %d episodes (seeds %llu..%llu), ", spec.Name().c_str(),
                policy_name.c_str(), episodes, static_cast<unsigned long long>(seed),
                static_cast<unsigned long long>(seed + episodes - 1));
    if (baseline)
      std::printf("%s: raw actions, no safety layer\n", method.c_str());
    else
      std::printf("solver %s, eps' %g m\n", SolverName(choice.solver), choice.eps_m);
    std::printf(
        "reward %.3f +- %.3f (standard error %.3f)   cost %.2f +- %.2f (standard error %.2f)   "
        "episodes with a success %.0f%%\n",
        sum.reward_mean, sum.reward_std, sum.reward_se, sum.cost_mean, sum.cost_std, sum.cost_se,
        100 * sum.success_rate);
    if (!baseline)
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
