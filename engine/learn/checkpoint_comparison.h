// Two sweeps of `semdp eval --checkpoints` (their checkpoint_evals.json) on the same episodes,
// compared at equal training steps: how two runs (another seed, flip rule or follower) differ
// across training, each step's paired difference with its standard error. The rows of a
// sweep are the actors a run kept, one per --every env steps, so two runs' rows meet in the
// same interval [k * every, (k + 1) * every) rather than at the same step.
#pragma once

#include <string>
#include <vector>

#include "engine/core/json.h"
#include "engine/core/line_plot.h"
#include "engine/learn/eval_comparison.h"

namespace semdp::learn {

// True when `j` is a checkpoint sweep (an object with "checkpoints" and "rows"), not one
// evaluation.
bool IsCheckpointSweep(const Json& j);

struct CheckpointEvals {
  std::string source;       // where it was read from, for messages
  std::string env;          // the environment
  std::string checkpoints;  // the actors' folder it evaluated
  long long every = 0;      // its --every (0: every actor)
  struct Row {
    long long env_steps = 0;
    int flipped = 0;  // episodes ended by a flip (0 in sweeps written before it was counted)
    EvalRecord eval;  // the row as one evaluation: the head's env, seed and settings
  };
  std::vector<Row> rows;  // in the file's order (ascending env steps)
};

// Reads a parsed checkpoint_evals.json. Throws semdp::Error (bad input), naming `source` and
// the row, when it is not one: a missing or mistyped key, no rows, rows out of step order, or a
// row whose per-episode lists are not "episodes" long.
CheckpointEvals CheckpointEvalsFromJson(const Json& j, const std::string& source);

struct CheckpointComparison {
  std::string env;
  int episodes = 0;
  long long seed = 0;
  long long every = 0;  // the interval rows are paired in
  // The settings that differ between the sweeps (as CompareEvals lists them, without policy
  // and follower, which are per row).
  std::vector<EvalComparison::Change> changes;
  struct Pair {
    long long interval_start = 0;  // k * every
    size_t a = 0, b = 0;           // row indices
    EvalComparison c;              // B - A on that step's episodes
  };
  std::vector<Pair> pairs;  // by interval
  // Rows without a partner: the other sweep has none in their interval, or they are the second
  // in it (a run's last actor shares the last interval with the one kept at its start).
  std::vector<long long> unpaired_a, unpaired_b;  // their env steps
};

// Pairs the rows of A and B by interval of `every` env steps (0: the sweeps' own --every, which
// must be the same and above 0): in each interval the first row of each; B - A for each pair.
// Throws semdp::Error (bad input) when the sweeps are not of the same episodes (environment,
// first seed, count, single goal), when no interval holds a row of both, or when `every` is 0
// and the sweeps' own do not give one.
CheckpointComparison CompareCheckpointEvals(const CheckpointEvals& a, const CheckpointEvals& b,
                                            long long every, int episode_steps);

// The comparison as plot panels (WritePlotPng): each sweep's reward means at its rows' env
// steps (every row, paired or not; A blue, B orange), the paired reward difference B - A with a
// band of +- one standard error at the mean of each pair's two env steps (and a grey zero
// line), then each sweep's cost means, with a legend that names the runs (runs/NAME/actors:
// NAME).
std::vector<PlotPanel> CheckpointComparisonPanels(const CheckpointComparison& c,
                                                  const CheckpointEvals& a,
                                                  const CheckpointEvals& b);

// The comparison as a table (text) and as JSON.
std::string CheckpointComparisonText(const CheckpointComparison& c, const CheckpointEvals& a,
                                     const CheckpointEvals& b);
Json CheckpointComparisonJson(const CheckpointComparison& c, const CheckpointEvals& a,
                              const CheckpointEvals& b);

}  // namespace semdp::learn
