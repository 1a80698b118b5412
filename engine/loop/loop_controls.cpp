#include "engine/loop/loop_controls.h"

#include <cmath>
#include <cstdio>

#include "engine/core/error.h"
#include "engine/planner/plan_problem.h"

namespace semdp {
namespace {

bool Mass(Robot r) {
  return r == Robot::kMass;
}
bool Wheeled(Robot r) {
  return r == Robot::kPoint || r == Robot::kCar;
}

}  // namespace

const std::vector<LoopControl>& LoopControls() {
  static const std::vector<LoopControl> kControls = {
      {ControlGroup::kPlanner, "eps", "eps' m", "%.3f", false, 0.01, 5, 0.1, 1.0, nullptr,
       [](const LoopSettings& s) { return s.eps_m; },
       [](LoopSettings* s, double v) { s->eps_m = v; }},
      {ControlGroup::kPlanner, "lambda0", "lambda0", "%.0f", false, 1e-3, 1e6, 1, 64, nullptr,
       [](const LoopSettings& s) { return s.planner.lambda0; },
       [](LoopSettings* s, double v) { s->planner.lambda0 = v; }},
      {ControlGroup::kPlanner, "lambda_max", "lambda max", "%.0f", false, 1e-3, 1e9, 1, 4096,
       nullptr, [](const LoopSettings& s) { return s.planner.lambda_max; },
       [](LoopSettings* s, double v) { s->planner.lambda_max = v; }},
      {ControlGroup::kPlanner, "escalation", "escalation", "%.2f", false, 1.01, 100, 1.1, 8,
       nullptr, [](const LoopSettings& s) { return s.planner.escalation; },
       [](LoopSettings* s, double v) { s->planner.escalation = v; }},
      {ControlGroup::kPlanner, "margin", "margin m", "%.3f", false, 0, 1, 0, 0.2, nullptr,
       [](const LoopSettings& s) { return s.planner.hinge_margin_m; },
       [](LoopSettings* s, double v) { s->planner.hinge_margin_m = v; }},
      {ControlGroup::kPlanner, "iterations", "iterations", "%.0f", true, 1, kMaxPlannerIterations,
       1, 50, nullptr,
       [](const LoopSettings& s) { return static_cast<double>(s.planner.max_iterations); },
       [](LoopSettings* s, double v) { s->planner.max_iterations = static_cast<int>(v); }},
      {ControlGroup::kPlanner, "waypoints", "waypoints", "%.0f", true, 2, kMaxWaypoints, 2, 60,
       nullptr, [](const LoopSettings& s) { return static_cast<double>(s.waypoints); },
       [](LoopSettings* s, double v) { s->waypoints = static_cast<int>(v); }},
      // 0: no limit. The slider starts above 0 (a limit of 0.01 s would stop every plan).
      {ControlGroup::kPlanner, "time_limit", "time limit s", "%.2f", false, 0, 60, 0.05, 10,
       nullptr, [](const LoopSettings& s) { return s.planner.time_limit_s; },
       [](LoopSettings* s, double v) { s->planner.time_limit_s = v; }, "none"},
      {ControlGroup::kFollower, "d_min", "d_min m", "%.3f", false, 0.01, 2, 0.05, 0.6, nullptr,
       [](const LoopSettings& s) { return s.tracking_min_dist_m; },
       [](LoopSettings* s, double v) { s->tracking_min_dist_m = v; }},
      {ControlGroup::kFollower, "mass_gain", "gain", "%.2f", false, 0.1, 100, 0.5, 20, Mass,
       [](const LoopSettings& s) { return s.gains.mass_far; },
       [](LoopSettings* s, double v) { s->gains.mass_far = v; }},
      {ControlGroup::kFollower, "mass_gain_last", "gain (last)", "%.2f", false, 0.1, 100, 0.5, 20,
       Mass, [](const LoopSettings& s) { return s.gains.mass_last; },
       [](LoopSettings* s, double v) { s->gains.mass_last = v; }},
      {ControlGroup::kFollower, "cruise", "cruise m/s", "%.2f", false, 0.05, 5, 0.1, 1.5, Wheeled,
       [](const LoopSettings& s) { return s.gains.max_speed; },
       [](LoopSettings* s, double v) { s->gains.max_speed = v; }},
      {ControlGroup::kFollower, "turn_gain", "turn gain", "%.2f", false, 0.05, 50, 0.2, 6, Wheeled,
       [](const LoopSettings& s) { return s.gains.turn; },
       [](LoopSettings* s, double v) { s->gains.turn = v; }},
  };
  return kControls;
}

const LoopControl* FindLoopControl(const std::string& name) {
  for (const LoopControl& c : LoopControls())
    if (name == c.name) return &c;
  return nullptr;
}

void SetLoopControl(const LoopControl& c, double value, LoopSettings* settings) {
  if (!std::isfinite(value)) ThrowBadInput(std::string(c.name) + ": not a finite number");
  if (c.integer && value != std::floor(value))
    ThrowBadInput(std::string(c.name) + ": a whole number, got " + std::to_string(value));
  if (value < c.lo || value > c.hi) {
    char range[128];
    std::snprintf(range, sizeof range, "%s: %.6g is outside %.6g..%.6g", c.name, value, c.lo, c.hi);
    ThrowBadInput(range);
  }
  c.set(settings, value);
}

}  // namespace semdp
