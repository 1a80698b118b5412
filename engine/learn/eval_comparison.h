// Two `semdp eval --json` results of the same episodes (same environment, seeds and count),
// compared episode by episode: what changed between them (policy, follower, eps', solver...)
// and what that did to reward, cost and early ends. Paired differences cancel most of the
// episode-to-episode spread (which layout, which goals), so they tell a change of 0.2 from the
// luck of 500 episodes where two separate means cannot.
#pragma once

#include <string>
#include <vector>

#include "engine/core/json.h"

namespace semdp::learn {

// The parts of an `eval --json` result that a comparison reads.
struct EvalRecord {
  std::string source;  // where it was read from, for messages
  std::string env, policy, follower;
  long long seed = 0;
  bool single_goal = false;
  std::vector<double> rewards, costs;
  std::vector<double> steps;  // env steps per episode; empty in results written before it
  Json settings;              // the whole "settings" object
};

// Reads an eval result. Throws semdp::Error (bad input), naming `source`, when it is not one:
// not JSON, a missing or mistyped key, per-episode lists whose length is not "episodes", or an
// eps' sweep (it has no per-episode lists).
EvalRecord ParseEvalRecord(const std::string& json_text, const std::string& source);
// The same for JSON already parsed.
EvalRecord EvalRecordFromJson(const Json& j, const std::string& source);
// Json::Parse with `source` in front of a parse error (semdp::Error, bad input).
Json ParseJsonFile(const std::string& json_text, const std::string& source);
// j[key], which must be of `type` (named `type_name` in the message). Throws semdp::Error (bad
// input) with `where` in front: "not <what>: it has no "key"" when it is missing.
const Json& RequireKey(const Json& j, const std::string& key, Json::Type type,
                       const char* type_name, const std::string& where, const std::string& what);

// b[i] - a[i] over the episodes: mean, standard error of that mean (sample deviation over
// sqrt(n), 0 for one episode) and in how many episodes b is above, below or equal to a.
struct PairedDifference {
  double mean = 0, se = 0;
  int higher = 0, lower = 0, equal = 0;
};
// Throws semdp::Error (bad input) for lists of different or zero length.
PairedDifference Paired(const std::vector<double>& a, const std::vector<double>& b);

struct EvalComparison {
  int episodes = 0;
  long long seed = 0;
  std::string env;
  // Each setting that differs (policy, follower, then the "settings" keys in A's order, then
  // keys only one of them has): name, A's value, B's value, as JSON text.
  struct Change {
    std::string name, a, b;
  };
  std::vector<Change> changes;
  double reward_a = 0, reward_b = 0, cost_a = 0, cost_b = 0;  // means
  PairedDifference reward, cost;
  // Episodes that ended before `episode_steps` (for the Ant: a flip), when both results list
  // their episodes' steps and neither ends at the first goal; else has_early_ends is false.
  bool has_early_ends = false;
  int early_a = 0, early_b = 0;
  PairedDifference early;  // of the 0/1 indicator: a share, times 100 for points
};

// Compares A and B (B - A). Throws semdp::Error (bad input) when they are not the same
// episodes: another environment, first seed, episode count or single-goal setting.
EvalComparison CompareEvals(const EvalRecord& a, const EvalRecord& b, int episode_steps);

// The comparison as text (one block for a terminal) and as JSON.
Json PairedDifferenceJson(const PairedDifference& d);
Json ChangesJson(const std::vector<EvalComparison::Change>& changes);
std::string EvalComparisonText(const EvalComparison& c, const EvalRecord& a, const EvalRecord& b);
Json EvalComparisonJson(const EvalComparison& c, const EvalRecord& a, const EvalRecord& b);

}  // namespace semdp::learn
