// High-level policies: choose a' in [-1, 1]^2 (subgoal = kSubgoalRangeM * a', ego frame).
// "random" and "scripted" need no training; a trained SAC policy plugs in behind the same
// interface.
#pragma once
#include <algorithm>
#include <any>
#include <array>
#include <memory>
#include <string>
#include <utility>

#include "engine/core/rng.h"
#include "engine/env/env.h"

namespace semdp {

using HighAction = std::array<double, 2>;  // a', each in [-1, 1]

// a' with each value clipped to [-1, 1], as Safety Gym clips actions to the control range: the
// one rule for every caller that takes a' from outside (Python, a batch of environments).
inline HighAction ClipHighAction(const HighAction& a) {
  return {std::clamp(a[0], -1.0, 1.0), std::clamp(a[1], -1.0, 1.0)};
}

class SubgoalPolicy {
 public:
  virtual ~SubgoalPolicy() = default;
  virtual std::string name() const = 0;
  virtual void Reset(uint64_t /*seed*/) {}
  virtual HighAction Act(const Env& env) = 0;
  // What Act depends on besides the env (a random stream, a count of steps without progress),
  // kept with the loop's snapshots so that a loop put back at an earlier step asks the same
  // again. Empty for a policy without any (a trained policy's mean action).
  virtual std::any SaveState() const { return {}; }
  // A state of another kind (saved by another policy the loop ran before) changes nothing.
  virtual void RestoreState(const std::any& /*state*/) {}
};

// Plays back the a' its owner set in `next` before the plan (a trainer, a Python caller, a
// batch of environments): the owner knows exactly which a' each plan came from.
class PendingActionPolicy : public SubgoalPolicy {
 public:
  explicit PendingActionPolicy(std::string name = "external") : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  HighAction Act(const Env&) override { return next; }
  HighAction next{0, 0};

 private:
  std::string name_;
};

// Uniform a' (as the first 10,000 high-level training steps).
class RandomSubgoalPolicy : public SubgoalPolicy {
 public:
  explicit RandomSubgoalPolicy(uint64_t seed) : rng_(seed) {}
  std::string name() const override { return "random"; }
  void Reset(uint64_t seed) override { rng_ = Rng(seed ^ 0x5eedULL); }
  HighAction Act(const Env& env) override;
  std::any SaveState() const override { return rng_; }
  void RestoreState(const std::any& state) override {
    if (const Rng* rng = std::any_cast<Rng>(&state)) rng_ = *rng;
  }

 private:
  Rng rng_;
};

// Hand-written: Goal tasks aim at the goal; Push tasks get behind the box on the goal-box line,
// then push through it toward the goal. When the robot has not moved since the last call (the
// safety layer refuses the subgoal), it tries detours at growing angles, alternating sides.
class ScriptedSubgoalPolicy : public SubgoalPolicy {
 public:
  std::string name() const override { return "scripted"; }
  void Reset(uint64_t) override { s_ = {}; }
  HighAction Act(const Env& env) override;
  std::any SaveState() const override { return s_; }
  void RestoreState(const std::any& state) override {
    if (const State* s = std::any_cast<State>(&state)) s_ = *s;
  }

 private:
  struct State {
    int stuck = 0;  // high-level steps in a row without progress
    bool has_last = false;
    Point2 last_robot;  // where the robot was at the last call
  };
  Point2 Target(const Env& env) const;
  State s_;
};

// "random" or "scripted"; anything else is a bad-input error naming the valid choices.
std::unique_ptr<SubgoalPolicy> MakeSubgoalPolicy(const std::string& name, uint64_t seed);

// a' for a world-frame target, clipped to the policy's range.
HighAction HighActionTowards(const Env& env, const Point2& target_world);

}  // namespace semdp
