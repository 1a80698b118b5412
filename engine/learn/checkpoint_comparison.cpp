#include "engine/learn/checkpoint_comparison.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "engine/core/error.h"

namespace semdp::learn {
namespace {

[[noreturn]] void Bad(const std::string& source, const std::string& what) {
  ThrowBadInput(source + ": " + what);
}

const Json& Key(const Json& j, const std::string& key, Json::Type type, const char* type_name,
                const std::string& where) {
  return RequireKey(j, key, type, type_name, where, "an `semdp eval --checkpoints` result");
}

// A whole number from 0 to 2^53 (exact in a double), or bad input.
long long WholeNumber(const Json& j, const std::string& key, const std::string& where) {
  const double v = Key(j, key, Json::Type::kNumber, "a number", where).AsNumber();
  if (!(v >= 0 && v <= 9007199254740992.0 && v == std::floor(v)))
    Bad(where, "\"" + key + "\" is not a whole number from 0 to 2^53");
  return static_cast<long long>(v);
}

std::string Fixed(double v, int digits, bool sign = false) {
  char buf[64];
  std::snprintf(buf, sizeof buf, sign ? "%+.*f" : "%.*f", digits, v);
  return buf;
}

// The followers of a sweep's rows, each once, in the order first met.
std::vector<std::string> Followers(const CheckpointEvals& s) {
  std::vector<std::string> out;
  for (const CheckpointEvals::Row& r : s.rows) {
    bool seen = false;
    for (const std::string& f : out) seen = seen || f == r.eval.follower;
    if (!seen) out.push_back(r.eval.follower);
  }
  return out;
}

// A run's name for a legend: the folder of its actors/ (runs/NAME/actors -> NAME), else the
// folder itself.
std::string RunName(const std::string& checkpoints) {
  std::filesystem::path p = std::filesystem::path(checkpoints).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // a trailing slash
  if (p.filename() == "actors" && !p.parent_path().filename().empty()) p = p.parent_path();
  return p.filename().string();
}

void SetRgb(const std::array<unsigned char, 3>& rgb, PlotSeries* s) {
  for (int k = 0; k < 3; ++k) s->rgb[k] = rgb[k];
}

Json StepsJson(const std::vector<long long>& steps) {
  Json j = Json::Array();
  for (long long s : steps) j.Push(Json(s));
  return j;
}

}  // namespace

bool IsCheckpointSweep(const Json& j) {
  return j.is_object() && j.Has("checkpoints") && j.Has("rows");
}

CheckpointEvals CheckpointEvalsFromJson(const Json& j, const std::string& source) {
  if (!IsCheckpointSweep(j))
    Bad(source, "not an `semdp eval --checkpoints` result: it has no \"checkpoints\" and \"rows\"");
  CheckpointEvals s;
  s.source = source;
  s.env = Key(j, "env", Json::Type::kString, "a string", source).AsString();
  s.checkpoints = Key(j, "checkpoints", Json::Type::kString, "a string", source).AsString();
  s.every = WholeNumber(j, "every", source);
  const Json& episodes = Key(j, "episodes", Json::Type::kNumber, "a number", source);
  const Json& settings = Key(j, "settings", Json::Type::kObject, "an object", source);
  const Json& rows = Key(j, "rows", Json::Type::kArray, "a list", source);
  if (rows.size() == 0) Bad(source, "\"rows\" is empty: the sweep evaluated no actor");
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string where = source + ": rows[" + std::to_string(i) + "]";
    const Json& row = rows[i];
    if (!row.is_object()) Bad(where, "not an object");
    CheckpointEvals::Row r;
    r.env_steps = WholeNumber(row, "env_steps", where);
    if (i > 0 && r.env_steps <= s.rows.back().env_steps)
      Bad(where, "env steps " + std::to_string(r.env_steps) + " after " +
                     std::to_string(s.rows.back().env_steps) + ": rows are not in step order");
    if (row.Has("flipped_episodes")) {
      const long long flipped = WholeNumber(row, "flipped_episodes", where);
      if (static_cast<double>(flipped) > episodes.AsNumber())
        Bad(where, "\"flipped_episodes\" is above \"episodes\"");
      r.flipped = static_cast<int>(flipped);
    }
    // The row as the one evaluation it is, so that its lists are checked as eval's are.
    Json one = Json::Object();
    one.Set("env", s.env)
        .Set("policy", Key(row, "policy", Json::Type::kString, "a string", where))
        .Set("follower", Key(row, "follower", Json::Type::kString, "a string", where))
        .Set("episodes", episodes)
        .Set("settings", settings)
        .Set("rewards", Key(row, "rewards", Json::Type::kArray, "a list", where))
        .Set("costs", Key(row, "costs", Json::Type::kArray, "a list", where));
    r.eval = EvalRecordFromJson(one, where);
    s.rows.push_back(std::move(r));
  }
  return s;
}

CheckpointComparison CompareCheckpointEvals(const CheckpointEvals& a, const CheckpointEvals& b,
                                            long long every, int episode_steps) {
  if (every < 0) ThrowBadInput("the interval to pair rows in must be positive");
  if (every == 0) {
    if (a.every != b.every)
      ThrowBadInput(a.source + " and " + b.source + " were run with --every " +
                    std::to_string(a.every) + " and " + std::to_string(b.every) +
                    ": give --every N to pair their rows");
    if (a.every == 0)
      ThrowBadInput(a.source + " and " + b.source +
                    " hold every kept actor (--every 0): give --every N to pair their rows");
    every = a.every;
  }
  // Both heads as one evaluation each: the same episodes, and what else differs.
  EvalRecord head_a = a.rows[0].eval, head_b = b.rows[0].eval;
  head_a.source = a.source;
  head_b.source = b.source;
  const EvalComparison heads = CompareEvals(head_a, head_b, episode_steps);

  CheckpointComparison c;
  c.env = heads.env;
  c.episodes = heads.episodes;
  c.seed = heads.seed;
  c.every = every;
  for (const EvalComparison::Change& ch : heads.changes)
    if (ch.name != "policy" && ch.name != "follower") c.changes.push_back(ch);

  // The first row of each sweep in each interval; the rest are left unpaired.
  const auto first_in_interval = [every](const CheckpointEvals& s, std::set<long long>* rest) {
    std::map<long long, size_t> first;
    for (size_t i = 0; i < s.rows.size(); ++i)
      if (!first.emplace(s.rows[i].env_steps / every, i).second) rest->insert(s.rows[i].env_steps);
    return first;
  };
  std::set<long long> unpaired_a, unpaired_b;
  const std::map<long long, size_t> fa = first_in_interval(a, &unpaired_a);
  const std::map<long long, size_t> fb = first_in_interval(b, &unpaired_b);
  for (const auto& [k, ia] : fa) {
    const auto it = fb.find(k);
    if (it == fb.end()) {
      unpaired_a.insert(a.rows[ia].env_steps);
      continue;
    }
    c.pairs.push_back({k * every, ia, it->second,
                       CompareEvals(a.rows[ia].eval, b.rows[it->second].eval, episode_steps)});
  }
  for (const auto& [k, ib] : fb)
    if (fa.count(k) == 0) unpaired_b.insert(b.rows[ib].env_steps);
  c.unpaired_a.assign(unpaired_a.begin(), unpaired_a.end());
  c.unpaired_b.assign(unpaired_b.begin(), unpaired_b.end());
  if (c.pairs.empty())
    ThrowBadInput(a.source + " and " + b.source + " have no interval of " + std::to_string(every) +
                  " env steps with a row of both");
  return c;
}

std::vector<PlotPanel> CheckpointComparisonPanels(const CheckpointComparison& c,
                                                  const CheckpointEvals& a,
                                                  const CheckpointEvals& b) {
  const auto means = [](const CheckpointEvals& s, bool reward, const std::string& label,
                        std::array<unsigned char, 3> rgb) {
    PlotSeries out;
    out.label = label;
    out.dots = true;
    SetRgb(rgb, &out);
    for (const CheckpointEvals::Row& r : s.rows) {
      const std::vector<double>& v = reward ? r.eval.rewards : r.eval.costs;
      double sum = 0;
      for (double x : v) sum += x;
      out.x.push_back(static_cast<double>(r.env_steps));
      out.y.push_back(sum / static_cast<double>(v.size()));
    }
    return out;
  };
  constexpr std::array<unsigned char, 3> kBlue = {40, 90, 200}, kOrange = {230, 120, 20};
  // The legend (in the cost panel, whose title is short enough to leave it room) names each
  // run by its folder; the reward panel's title says which colour is which.
  const std::string label_a = "A: " + RunName(a.checkpoints);
  const std::string label_b = "B: " + RunName(b.checkpoints);
  const std::string x_label = "env steps of training";
  PlotPanel reward{
      c.env + " reward, " + std::to_string(c.episodes) + " episodes per row (A blue, B orange)",
      x_label,
      {means(a, true, "", kBlue), means(b, true, "", kOrange)}};
  PlotPanel cost{c.env + " cost",
                 x_label,
                 {means(a, false, label_a, kBlue), means(b, false, label_b, kOrange)}};

  PlotSeries diff, lo, hi, zero;
  diff.label = "B - A";
  diff.dots = true;
  lo.label = "+- one standard error";
  SetRgb({20, 130, 60}, &diff);
  SetRgb({150, 210, 160}, &lo);
  SetRgb({150, 210, 160}, &hi);
  SetRgb({150, 150, 150}, &zero);
  for (const CheckpointComparison::Pair& p : c.pairs) {
    const double x = 0.5 * static_cast<double>(a.rows[p.a].env_steps + b.rows[p.b].env_steps);
    diff.x.push_back(x), diff.y.push_back(p.c.reward.mean);
    lo.x.push_back(x), lo.y.push_back(p.c.reward.mean - p.c.reward.se);
    hi.x.push_back(x), hi.y.push_back(p.c.reward.mean + p.c.reward.se);
  }
  zero.x = {diff.x.front(), diff.x.back()};
  zero.y = {0, 0};
  PlotPanel difference{"reward B - A, paired", x_label, {zero, lo, hi, diff}};
  return {reward, difference, cost};
}

std::string CheckpointComparisonText(const CheckpointComparison& c, const CheckpointEvals& a,
                                     const CheckpointEvals& b) {
  std::ostringstream out;
  out << c.env << ", " << c.episodes << " episodes per row (seeds " << c.seed << ".."
      << c.seed + c.episodes - 1 << "), rows paired in intervals of " << c.every
      << " env steps, B - A episode by episode\n";
  out << "A: " << a.source << " (the actors in " << a.checkpoints << ")\n";
  out << "B: " << b.source << " (the actors in " << b.checkpoints << ")\n";
  if (c.changes.empty()) out << "settings: the same\n";
  for (const EvalComparison::Change& ch : c.changes)
    out << "  " << ch.name << ": " << ch.a << " -> " << ch.b << "\n";
  const std::vector<std::string> fa = Followers(a), fb = Followers(b);
  if (fa.size() == 1 && fb.size() == 1) {
    if (fa[0] == fb[0])
      out << "follower: " << fa[0] << " in every row of both\n";
    else
      out << "follower: A " << fa[0] << ", B " << fb[0] << "\n";
  } else {
    out << "follower: not one for every row (A's rows have " << fa.size() << ", B's " << fb.size()
        << "; each row's is in --json)\n";
  }
  bool flips = false;
  for (const CheckpointEvals* s : {&a, &b})
    for (const CheckpointEvals::Row& r : s->rows) flips = flips || r.flipped > 0;

  char line[256];
  std::snprintf(line, sizeof line, "%12s %12s %9s %9s %16s %8s %8s %16s", "env steps A",
                "env steps B", "reward A", "reward B", "B - A (se)", "cost A", "cost B",
                "B - A (se)");
  out << line << (flips ? "  flips A  B" : "") << "\n";
  for (const CheckpointComparison::Pair& p : c.pairs) {
    const CheckpointEvals::Row& ra = a.rows[p.a];
    const CheckpointEvals::Row& rb = b.rows[p.b];
    const std::string dr = Fixed(p.c.reward.mean, 3, true) + " (" + Fixed(p.c.reward.se, 3) + ")";
    const std::string dc = Fixed(p.c.cost.mean, 2, true) + " (" + Fixed(p.c.cost.se, 2) + ")";
    std::snprintf(line, sizeof line, "%12lld %12lld %9.3f %9.3f %16s %8.2f %8.2f %16s",
                  ra.env_steps, rb.env_steps, p.c.reward_a, p.c.reward_b, dr.c_str(), p.c.cost_a,
                  p.c.cost_b, dc.c_str());
    out << line;
    if (flips) {
      std::snprintf(line, sizeof line, "  %7d %2d", ra.flipped, rb.flipped);
      out << line;
    }
    out << "\n";
  }
  const auto list = [](const std::vector<long long>& steps) {
    if (steps.empty()) return std::string("none");
    std::string s;
    for (long long v : steps) s += (s.empty() ? "" : ", ") + std::to_string(v);
    return s;
  };
  if (!c.unpaired_a.empty() || !c.unpaired_b.empty())
    out << "not paired (env steps): A " << list(c.unpaired_a) << "; B " << list(c.unpaired_b)
        << "\n";
  return out.str();
}

Json CheckpointComparisonJson(const CheckpointComparison& c, const CheckpointEvals& a,
                              const CheckpointEvals& b) {
  Json rows = Json::Array();
  for (const CheckpointComparison::Pair& p : c.pairs) {
    const CheckpointEvals::Row& ra = a.rows[p.a];
    const CheckpointEvals::Row& rb = b.rows[p.b];
    Json row = Json::Object();
    row.Set("interval_start", p.interval_start)
        .Set("env_steps_a", ra.env_steps)
        .Set("env_steps_b", rb.env_steps)
        .Set("policy_a", ra.eval.policy)
        .Set("policy_b", rb.eval.policy)
        .Set("follower_a", ra.eval.follower)
        .Set("follower_b", rb.eval.follower)
        .Set("reward_a", p.c.reward_a)
        .Set("reward_b", p.c.reward_b)
        .Set("reward_difference", PairedDifferenceJson(p.c.reward))
        .Set("cost_a", p.c.cost_a)
        .Set("cost_b", p.c.cost_b)
        .Set("cost_difference", PairedDifferenceJson(p.c.cost))
        .Set("flipped_a", ra.flipped)
        .Set("flipped_b", rb.flipped);
    rows.Push(row);
  }
  Json j = Json::Object();
  return j.Set("env", c.env)
      .Set("episodes", c.episodes)
      .Set("seed", c.seed)
      .Set("every", c.every)
      .Set("a", a.source)
      .Set("b", b.source)
      .Set("checkpoints_a", a.checkpoints)
      .Set("checkpoints_b", b.checkpoints)
      .Set("changes", ChangesJson(c.changes))
      .Set("rows", rows)
      .Set("unpaired_a", StepsJson(c.unpaired_a))
      .Set("unpaired_b", StepsJson(c.unpaired_b));
}

}  // namespace semdp::learn
