// A training run's log: one row per episode and per evaluation episode, written as log.csv
// (header below) and drawn as curves.png (reward and cost per episode, their trailing mean,
// the evaluations' means). A resumed run reads the rows back up to its checkpoint.
#pragma once
#include <string>
#include <vector>

namespace semdp::learn {

struct TrainingLogRow {
  std::string kind;  // episode | eval
  long long env_steps = 0, high_steps = 0, episode = 0, updates = 0;
  double reward = 0, cost = 0, lagrange = 0, alpha = 0, wall_s = 0;
  int goals = 0;
};

extern const char* const kTrainingLogHeader;  // the CSV's first line, with its newline

class TrainingLog {
 public:
  void Add(const TrainingLogRow& row) { rows_.push_back(row); }
  const std::vector<TrainingLogRow>& rows() const { return rows_; }
  // The rows of `path` up to env step `env_steps` (later ones belonged to an interrupted run).
  // Throws semdp::Error (bad input) for a file that is not a semdp training log.
  void LoadUpTo(const std::string& path, long long env_steps);
  // Both files, atomically.
  void Write(const std::string& csv_path, const std::string& png_path) const;

 private:
  std::vector<TrainingLogRow> rows_;
};

}  // namespace semdp::learn
