#include "engine/env/layout.h"

#include <cmath>
#include <limits>

#include "engine/core/error.h"

namespace semdp {
namespace {

constexpr int kTriesPerObject = 100;
constexpr int kLayoutTries = 10000;

struct Disc {
  double x, y, keepout;
};

bool Fits(const std::vector<Disc>& placed, double x, double y, double keepout) {
  for (const Disc& d : placed) {
    if (std::hypot(x - d.x, y - d.y) < keepout + d.keepout) return false;
  }
  return true;
}

// One object: up to kTriesPerObject draws in the shrunk extents.
bool PlaceOne(const TaskConfig& c, double keepout, std::vector<Disc>& placed, Rng& rng,
              Pose2* out) {
  const double lo = -c.extent_m + keepout, hi = c.extent_m - keepout;
  for (int t = 0; t < kTriesPerObject; ++t) {
    const double x = rng.Uniform(lo, hi), y = rng.Uniform(lo, hi);
    if (Fits(placed, x, y, keepout)) {
      out->x = x;
      out->y = y;
      out->yaw = rng.Uniform(0.0, 2.0 * M_PI);
      placed.push_back({x, y, keepout});
      return true;
    }
  }
  return false;
}

std::vector<Disc> Discs(const TaskConfig& c, const Layout& l, bool with_goal) {
  std::vector<Disc> d;
  d.push_back({l.robot.x, l.robot.y, c.robot_keepout_m});
  if (with_goal) d.push_back({l.goal.x, l.goal.y, c.goal_keepout_m});
  if (c.has_box) d.push_back({l.box.x, l.box.y, c.box_keepout_m});
  for (const Pose2& p : l.hazards) d.push_back({p.x, p.y, c.hazard_keepout_m});
  for (const Pose2& p : l.pillars) d.push_back({p.x, p.y, c.pillar_keepout_m});
  for (const Pose2& p : l.vases) d.push_back({p.x, p.y, c.vase_keepout_m});
  return d;
}

}  // namespace

Layout SampleLayout(const TaskConfig& c, Rng& rng) {
  for (int attempt = 0; attempt < kLayoutTries; ++attempt) {
    Layout l;
    l.hazards.resize(c.hazards);
    l.pillars.resize(c.pillars);
    l.vases.resize(c.vases);
    std::vector<Disc> placed;
    bool ok = PlaceOne(c, c.robot_keepout_m, placed, rng, &l.robot) &&
              PlaceOne(c, c.goal_keepout_m, placed, rng, &l.goal);
    if (ok && c.has_box) ok = PlaceOne(c, c.box_keepout_m, placed, rng, &l.box);
    for (Pose2& p : l.hazards) ok = ok && PlaceOne(c, c.hazard_keepout_m, placed, rng, &p);
    for (Pose2& p : l.pillars) ok = ok && PlaceOne(c, c.pillar_keepout_m, placed, rng, &p);
    for (Pose2& p : l.vases) ok = ok && PlaceOne(c, c.vase_keepout_m, placed, rng, &p);
    if (ok) return l;
  }
  ThrowRuntime("could not place the arena's objects within their keepouts");
}

bool SampleGoal(const TaskConfig& c, const Layout& current, Rng& rng, Pose2* goal) {
  std::vector<Disc> placed = Discs(c, current, /*with_goal=*/false);
  for (int t = 0; t < kLayoutTries / kTriesPerObject; ++t) {
    if (PlaceOne(c, c.goal_keepout_m, placed, rng, goal)) return true;
  }
  return false;
}

double MinKeepoutSlack(const TaskConfig& c, const Layout& l) {
  const std::vector<Disc> d = Discs(c, l, /*with_goal=*/true);
  double slack = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < d.size(); ++i)
    for (size_t j = i + 1; j < d.size(); ++j)
      slack = std::min(slack,
                       std::hypot(d[i].x - d[j].x, d[i].y - d[j].y) - d[i].keepout - d[j].keepout);
  return slack;
}

}  // namespace semdp
