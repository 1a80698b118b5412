#include "engine/learn/training_log.h"

#include <cstdio>
#include <exception>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/line_plot.h"

namespace semdp::learn {

const char* const kTrainingLogHeader =
    "kind,env_steps,high_steps,episode,reward,cost,goals,lagrange_multiplier,alpha,updates,"
    "wall_s\n";

namespace {

std::string RowText(const TrainingLogRow& r) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%s,%lld,%lld,%lld,%.6g,%.6g,%d,%.6g,%.6g,%lld,%.1f\n",
                r.kind.c_str(), r.env_steps, r.high_steps, r.episode, r.reward, r.cost, r.goals,
                r.lagrange, r.alpha, r.updates, r.wall_s);
  return buf;
}

TrainingLogRow ParseRow(const std::string& line, const std::string& path) {
  TrainingLogRow r;
  std::stringstream ss(line);
  std::string f;
  std::vector<std::string> v;
  while (std::getline(ss, f, ',')) v.push_back(f);
  if (v.size() != 11) ThrowBadInput(path + ": malformed log row '" + line + "'");
  try {
    r.kind = v[0];
    r.env_steps = std::stoll(v[1]);
    r.high_steps = std::stoll(v[2]);
    r.episode = std::stoll(v[3]);
    r.reward = std::stod(v[4]);
    r.cost = std::stod(v[5]);
    r.goals = std::stoi(v[6]);
    r.lagrange = std::stod(v[7]);
    r.alpha = std::stod(v[8]);
    r.updates = std::stoll(v[9]);
    r.wall_s = std::stod(v[10]);
  } catch (const std::exception&) {
    ThrowBadInput(path + ": malformed log row '" + line + "'");
  }
  return r;
}

}  // namespace

void TrainingLog::LoadUpTo(const std::string& path, long long env_steps) {
  std::stringstream ss(ReadUserFile(path));
  std::string line;
  std::getline(ss, line);
  if (line + "\n" != kTrainingLogHeader) ThrowBadInput(path + ": not a semdp training log");
  while (std::getline(ss, line))
    if (!line.empty()) {
      TrainingLogRow r = ParseRow(line, path);
      if (r.env_steps <= env_steps) rows_.push_back(r);
    }
}

void TrainingLog::Write(const std::string& csv_path, const std::string& png_path) const {
  std::string text = kTrainingLogHeader;
  for (const TrainingLogRow& r : rows_) text += RowText(r);
  WriteFileAtomic(csv_path, text);
  PlotPanel reward{"reward per episode", "env steps", {}},
      cost{"cost per episode", "env steps", {}};
  // Training episodes as they come (light), their trailing mean over kSmoothEpisodes (dark,
  // readable when thousands of episodes fill the band), evaluations as the mean over their
  // episodes.
  constexpr int kSmoothEpisodes = 100;
  PlotSeries tr{"train", {}, {}, {175, 195, 235}}, er{"eval", {}, {}, {220, 80, 30}};
  PlotSeries tc{"train", {}, {}, {175, 195, 235}}, ec{"eval", {}, {}, {220, 80, 30}};
  long long eval_at = -1;
  int eval_n = 0;
  for (const TrainingLogRow& r : rows_) {
    if (r.kind != "eval") {
      tr.x.push_back(static_cast<double>(r.env_steps));
      tr.y.push_back(r.reward);
      tc.x.push_back(static_cast<double>(r.env_steps));
      tc.y.push_back(r.cost);
      continue;
    }
    if (r.env_steps != eval_at) {
      eval_at = r.env_steps;
      eval_n = 0;
      er.x.push_back(static_cast<double>(r.env_steps));
      er.y.push_back(0);
      ec.x.push_back(static_cast<double>(r.env_steps));
      ec.y.push_back(0);
    }
    ++eval_n;
    er.y.back() += (r.reward - er.y.back()) / eval_n;
    ec.y.back() += (r.cost - ec.y.back()) / eval_n;
  }
  er.label = "eval (mean)";
  ec.label = "eval (mean)";
  const std::string smooth_label = "train (mean of " + std::to_string(kSmoothEpisodes) + ")";
  const PlotSeries trm = TrailingMean(tr, kSmoothEpisodes, smooth_label, {30, 60, 160});
  const PlotSeries tcm = TrailingMean(tc, kSmoothEpisodes, smooth_label, {30, 60, 160});
  reward.series = {tr, trm, er};
  cost.series = {tc, tcm, ec};
  WritePlotPng(png_path, {reward, cost});
}

}  // namespace semdp::learn
