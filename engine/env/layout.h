// Random arena layouts: robot, goal, box, hazards, pillars and vases placed uniformly in the
// extents shrunk by each keepout, with pairwise distance at least the sum of both keepouts and a
// random yaw each (reference section 5). Deterministic for a given Rng state.
#pragma once

#include <vector>

#include "engine/core/rng.h"
#include "engine/env/task_config.h"

namespace semdp {

struct Pose2 {
  double x = 0, y = 0, yaw = 0;  // metres, metres, radians
};

struct Layout {
  Pose2 robot, goal, box;  // box unused without one
  std::vector<Pose2> hazards, pillars, vases;
};

// Throws semdp::Error (runtime) if no layout fits after many whole-layout retries.
Layout SampleLayout(const TaskConfig& config, Rng& rng);

// A new goal away from the current positions of everything else. Returns false (and leaves
// *goal alone) if none fits after many tries.
bool SampleGoal(const TaskConfig& config, const Layout& current, Rng& rng, Pose2* goal);

// Smallest (distance - keepout_a - keepout_b) over all pairs; >= 0 means the layout honours
// every keepout. Used by tests.
double MinKeepoutSlack(const TaskConfig& config, const Layout& layout);

}  // namespace semdp
