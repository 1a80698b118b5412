#include "engine/learn/eval_comparison.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/core/error.h"
#include "engine/learn/rollouts.h"

namespace semdp::learn {
namespace {

// Throws with the file's name in front, so that the one error line says which input is bad.
[[noreturn]] void Bad(const std::string& source, const std::string& what) {
  ThrowBadInput(source + ": " + what);
}

const Json& Key(const Json& j, const std::string& key, Json::Type type, const char* type_name,
                const std::string& source) {
  return RequireKey(j, key, type, type_name, source, "an `semdp eval --json` result");
}

std::vector<double> Numbers(const Json& j, const std::string& key, size_t n,
                            const std::string& source) {
  const Json& list = Key(j, key, Json::Type::kArray, "a list", source);
  if (list.size() != n)
    Bad(source, "\"" + key + "\" lists " + std::to_string(list.size()) +
                    " episodes but \"episodes\" is " + std::to_string(n));
  std::vector<double> out;
  out.reserve(n);
  for (const Json& v : list.AsArray()) {
    if (!v.is_number()) Bad(source, "\"" + key + "\" holds a value that is not a number");
    out.push_back(v.AsNumber());
  }
  return out;
}

std::string Fixed(double v, int digits, bool sign = false) {
  char buf[64];
  std::snprintf(buf, sizeof buf, sign ? "%+.*f" : "%.*f", digits, v);
  return buf;
}

// "B higher in 260, lower in 230, equal in 10 episodes".
std::string Counts(const PairedDifference& d) {
  return "B higher in " + std::to_string(d.higher) + ", lower in " + std::to_string(d.lower) +
         ", equal in " + std::to_string(d.equal);
}

}  // namespace

const Json& RequireKey(const Json& j, const std::string& key, Json::Type type,
                       const char* type_name, const std::string& where, const std::string& what) {
  if (!j.Has(key)) Bad(where, "not " + what + ": it has no \"" + key + "\"");
  const Json& v = j.Get(key);
  if (v.type() != type) Bad(where, "\"" + key + "\" is not " + type_name);
  return v;
}

Json PairedDifferenceJson(const PairedDifference& d) {
  Json j = Json::Object();
  return j.Set("mean", d.mean)
      .Set("se", d.se)
      .Set("b_higher", d.higher)
      .Set("b_lower", d.lower)
      .Set("equal", d.equal);
}

Json ChangesJson(const std::vector<EvalComparison::Change>& changes) {
  Json out = Json::Array();
  for (const EvalComparison::Change& ch : changes) {
    Json row = Json::Object();
    out.Push(row.Set("name", ch.name).Set("a", ch.a).Set("b", ch.b));
  }
  return out;
}

Json ParseJsonFile(const std::string& json_text, const std::string& source) {
  try {
    return Json::Parse(json_text);
  } catch (const Error& e) {
    Bad(source, e.what());
  }
}

EvalRecord ParseEvalRecord(const std::string& json_text, const std::string& source) {
  return EvalRecordFromJson(ParseJsonFile(json_text, source), source);
}

EvalRecord EvalRecordFromJson(const Json& j, const std::string& source) {
  if (!j.is_object()) Bad(source, "not an `semdp eval --json` result: not a JSON object");
  if (j.Has("sweep"))
    Bad(source, "an eps' sweep has no per-episode results to pair; compare single evaluations");
  EvalRecord r;
  r.source = source;
  r.env = Key(j, "env", Json::Type::kString, "a string", source).AsString();
  r.policy = Key(j, "policy", Json::Type::kString, "a string", source).AsString();
  // Results written before evaluations named their follower have none; they compare as "".
  if (j.Has("follower"))
    r.follower = Key(j, "follower", Json::Type::kString, "a string", source).AsString();
  const Json& episodes = Key(j, "episodes", Json::Type::kNumber, "a number", source);
  const double n = episodes.AsNumber();
  if (!(n >= 1 && n <= 1e7 && n == std::floor(n)))
    Bad(source, "\"episodes\" is not a whole number from 1 to 10000000");
  r.settings = Key(j, "settings", Json::Type::kObject, "an object", source);
  const Json& seed = Key(r.settings, "seed", Json::Type::kNumber, "a number", source);
  // Seeds above 2^53 are not exact in a double; no evaluation starts that high.
  if (seed.AsNumber() != std::floor(seed.AsNumber()) || seed.AsNumber() < 0 ||
      seed.AsNumber() > 9007199254740992.0)
    Bad(source, "\"settings\".\"seed\" is not a whole number from 0 to 2^53");
  r.seed = seed.AsInt64();
  if (r.settings.Has("single_goal"))
    r.single_goal =
        Key(r.settings, "single_goal", Json::Type::kBool, "true or false", source).AsBool();
  const size_t count = static_cast<size_t>(n);
  r.rewards = Numbers(j, "rewards", count, source);
  r.costs = Numbers(j, "costs", count, source);
  if (j.Has("steps")) r.steps = Numbers(j, "steps", count, source);
  return r;
}

PairedDifference Paired(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty())
    ThrowBadInput("paired lists must be of one length of at least 1 (got " +
                  std::to_string(a.size()) + " and " + std::to_string(b.size()) + ")");
  PairedDifference d;
  std::vector<double> diff(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    diff[i] = b[i] - a[i];
    d.higher += b[i] > a[i];
    d.lower += b[i] < a[i];
    d.equal += b[i] == a[i];
  }
  double std_dev = 0;
  MeanStd(diff, &d.mean, &std_dev);
  d.se = StandardError(diff);
  return d;
}

EvalComparison CompareEvals(const EvalRecord& a, const EvalRecord& b, int episode_steps) {
  const auto not_same = [&](const std::string& what) {
    ThrowBadInput(a.source + " and " + b.source + " are not the same episodes: " + what);
  };
  if (a.env != b.env) not_same("environment " + a.env + " against " + b.env);
  if (a.seed != b.seed)
    not_same("first seed " + std::to_string(a.seed) + " against " + std::to_string(b.seed));
  if (a.rewards.size() != b.rewards.size())
    not_same(std::to_string(a.rewards.size()) + " episodes against " +
             std::to_string(b.rewards.size()));
  if (a.single_goal != b.single_goal) not_same("one ends each episode at its first goal");

  EvalComparison c;
  c.episodes = static_cast<int>(a.rewards.size());
  c.seed = a.seed;
  c.env = a.env;
  const auto change = [&](const std::string& name, const std::string& va, const std::string& vb) {
    if (va != vb) c.changes.push_back({name, va, vb});
  };
  change("policy", Json(a.policy).Dump(), Json(b.policy).Dump());
  change("follower", Json(a.follower).Dump(), Json(b.follower).Dump());
  for (const auto& [key, value] : a.settings.Items())
    change(key, value.Dump(), b.settings.Has(key) ? b.settings.Get(key).Dump() : "(none)");
  for (const auto& [key, value] : b.settings.Items())
    if (!a.settings.Has(key)) change(key, "(none)", value.Dump());

  double std_dev = 0;
  MeanStd(a.rewards, &c.reward_a, &std_dev);
  MeanStd(b.rewards, &c.reward_b, &std_dev);
  MeanStd(a.costs, &c.cost_a, &std_dev);
  MeanStd(b.costs, &c.cost_b, &std_dev);
  c.reward = Paired(a.rewards, b.rewards);
  c.cost = Paired(a.costs, b.costs);
  if (!a.steps.empty() && !b.steps.empty() && !a.single_goal) {
    c.has_early_ends = true;
    std::vector<double> ea(a.steps.size()), eb(b.steps.size());
    for (size_t i = 0; i < ea.size(); ++i) {
      ea[i] = a.steps[i] < episode_steps ? 1.0 : 0.0;
      eb[i] = b.steps[i] < episode_steps ? 1.0 : 0.0;
      c.early_a += static_cast<int>(ea[i]);
      c.early_b += static_cast<int>(eb[i]);
    }
    c.early = Paired(ea, eb);
  }
  return c;
}

std::string EvalComparisonText(const EvalComparison& c, const EvalRecord& a, const EvalRecord& b) {
  std::ostringstream out;
  out << c.env << ", " << c.episodes << " episodes (seeds " << c.seed << ".."
      << c.seed + c.episodes - 1 << "), B - A episode by episode\n";
  out << "A: " << a.source << "\nB: " << b.source << "\n";
  if (c.changes.empty()) out << "settings: the same (policy, follower and every setting)\n";
  for (const EvalComparison::Change& ch : c.changes)
    out << "  " << ch.name << ": " << ch.a << " -> " << ch.b << "\n";
  const auto line = [&](const char* what, double ma, double mb, const PairedDifference& d,
                        int digits) {
    out << what << ": A " << Fixed(ma, digits) << ", B " << Fixed(mb, digits) << ", B - A "
        << Fixed(d.mean, digits, true) << " (standard error " << Fixed(d.se, digits);
    if (d.se > 0) out << ", " << Fixed(d.mean / d.se, 1) << " standard errors";
    out << "); " << Counts(d) << "\n";
  };
  line("reward", c.reward_a, c.reward_b, c.reward, 3);
  line("cost", c.cost_a, c.cost_b, c.cost, 3);
  if (c.has_early_ends) {
    if (c.early_a == 0 && c.early_b == 0) {
      // Most robots cannot end an episode early; one line says so without a row of zeros.
      out << "ended early: none in A or B\n";
    } else {
      out << "ended early: A " << c.early_a << ", B " << c.early_b << " of " << c.episodes
          << ", B - A " << Fixed(100 * c.early.mean, 1, true) << " points (standard error "
          << Fixed(100 * c.early.se, 1) << ")\n";
    }
  }
  return out.str();
}

Json EvalComparisonJson(const EvalComparison& c, const EvalRecord& a, const EvalRecord& b) {
  Json j = Json::Object();
  j.Set("env", c.env)
      .Set("episodes", c.episodes)
      .Set("seed", c.seed)
      .Set("a", a.source)
      .Set("b", b.source)
      .Set("changes", ChangesJson(c.changes))
      .Set("reward_a", c.reward_a)
      .Set("reward_b", c.reward_b)
      .Set("reward_difference", PairedDifferenceJson(c.reward))
      .Set("cost_a", c.cost_a)
      .Set("cost_b", c.cost_b)
      .Set("cost_difference", PairedDifferenceJson(c.cost));
  if (c.has_early_ends)
    j.Set("ended_early_a", c.early_a)
        .Set("ended_early_b", c.early_b)
        .Set("ended_early_difference", PairedDifferenceJson(c.early));
  return j;
}

}  // namespace semdp::learn
