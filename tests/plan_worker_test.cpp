// Planning off the caller's thread (PlanWorker) and the planners' stop conditions: a finished
// plan equals the synchronous one, the newest request wins, a cancelled plan is never
// delivered, a time limit or a stop request ends a plan early and says so. No timing is
// asserted: waits are bounded polls that fail the test only if nothing ever arrives.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "engine/core/error.h"
#include "engine/env/env.h"
#include "engine/loop/semdp_runner.h"
#include "engine/loop/subgoal_policy.h"
#include "engine/planner/ipopt_planner.h"
#include "engine/planner/lm_planner.h"
#include "engine/planner/plan_worker.h"

namespace semdp {
namespace {

PlanProblem Wall(double subgoal_y = 0.1) {
  PlanProblem p;
  p.subgoal = Vec2(2.0, subgoal_y);
  for (double y = -0.6; y <= 0.61; y += 0.2) p.obstacles.push_back({1.0, y});
  p.eps_m = 0.5;
  return p;
}

// Polls until the worker delivers (at most ~60 s, then an empty result).
std::optional<PlanJobResult> AwaitFinished(PlanWorker* w) {
  for (int i = 0; i < 60000; ++i) {
    if (auto r = w->TakeFinished()) return r;
    if (!w->busy()) {
      if (auto r = w->TakeFinished()) return r;
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return std::nullopt;
}

TEST(PlanWorker, DeliversThePlanTheSynchronousPlannerMakes) {
  PlanWorker w;
  const PlanProblem p = Wall();
  const long long id = w.Submit(p, PlannerSettings::Paper(), SolverKind::kLm);
  const std::optional<PlanJobResult> r = AwaitFinished(&w);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->id, id);
  EXPECT_TRUE(r->error.empty());
  const PlanResult sync = LmPlanner().Plan(p, PlannerSettings::Paper());
  EXPECT_EQ(r->result.waypoints_ego, sync.waypoints_ego);
  EXPECT_EQ(r->result.trace.rounds.size(), sync.trace.rounds.size());
  EXPECT_EQ(r->result.trace.stopped, "");
  EXPECT_FALSE(w.TakeFinished().has_value());  // delivered once
}

TEST(PlanWorker, TheNewestRequestWinsAndCancelledPlansAreNeverDelivered) {
  PlanWorker w;
  // Several requests in a row, ipopt (the slow one) first: only the last is delivered.
  w.Submit(Wall(0.1), PlannerSettings::Tuned(), SolverKind::kIpopt);
  w.Submit(Wall(0.3), PlannerSettings::Tuned(), SolverKind::kIpopt);
  const long long last = w.Submit(Wall(-0.4), PlannerSettings::Tuned(), SolverKind::kLm);
  const std::optional<PlanJobResult> r = AwaitFinished(&w);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->id, last);
  EXPECT_DOUBLE_EQ(r->problem.subgoal.y(), -0.4);
  EXPECT_EQ(r->result.trace.solver, "lm");
  // A cancelled request: nothing arrives, and the worker goes idle.
  w.Submit(Wall(0.2), PlannerSettings::Tuned(), SolverKind::kIpopt);
  w.Cancel();
  EXPECT_FALSE(AwaitFinished(&w).has_value());
  EXPECT_FALSE(w.busy());
  // Bad input is reported with the result, not thrown on the worker.
  PlanProblem bad = Wall();
  bad.eps_m = -1;
  w.Submit(bad, PlannerSettings::Tuned(), SolverKind::kLm);
  const std::optional<PlanJobResult> e = AwaitFinished(&w);
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->error.find("eps'"), std::string::npos) << e->error;
}

TEST(PlannerStops, TimeLimitAndStopRequestEndAPlanAndSaySo) {
  const PlanProblem p = Wall();
  PlannerSettings s = PlannerSettings::Paper();
  const PlanResult full = LmPlanner().Plan(p, s);
  ASSERT_GE(full.trace.rounds.size(), 2u);
  s.time_limit_s = 1e-9;  // over after the first round
  const PlanResult timed = LmPlanner().Plan(p, s);
  EXPECT_EQ(timed.trace.stopped, "time limit");
  EXPECT_EQ(timed.trace.rounds.size(), 1u);
  EXPECT_EQ(timed.waypoints_ego, timed.trace.rounds.back().waypoints);
  s.time_limit_s = 0;
  s.should_stop = [] { return true; };
  EXPECT_EQ(LmPlanner().Plan(p, s).trace.stopped, "cancelled");
  // Ipopt stops at its next iteration.
  IpoptPlanner ipopt;
  PlannerSettings si = PlannerSettings::Tuned();
  const PlanResult ipopt_full = ipopt.Plan(p, si);
  EXPECT_EQ(ipopt_full.trace.stopped, "");
  si.time_limit_s = 1e-9;
  const PlanResult ipopt_timed = ipopt.Plan(p, si);
  EXPECT_EQ(ipopt_timed.trace.stopped, "time limit");
  EXPECT_LT(ipopt_timed.trace.rounds[0].iterations, ipopt_full.trace.rounds[0].iterations);
  EXPECT_EQ(ipopt_timed.trace.rounds[0].ipopt_status, "User_Requested_Stop");
  si.time_limit_s = -1;
  EXPECT_THROW(ipopt.Plan(p, si), Error);
}

// The runner's two-halves planning (as the viewer uses it with the worker) gives exactly the
// episode that PlanNow gives.
TEST(SemdpRunner, BeginAndAcceptPlanGiveThePlanNowEpisode) {
  Env a(ParseEnvName("PointGoal1")), b(ParseEnvName("PointGoal1"));
  ScriptedSubgoalPolicy pa, pb;
  SemdpRunner ra(&a, &pa), rb(&b, &pb);
  ra.Reset(3);
  rb.Reset(3);
  LmPlanner lm;
  for (int i = 0; i < 200; ++i) {
    if (rb.NeedsPlan()) {
      PlannerSettings ps;
      const PlanProblem p = rb.BeginPlan(&ps);
      rb.AcceptPlan(p, lm.Plan(p, ps), true);
    }
    ra.Step();
    rb.Step();
  }
  EXPECT_EQ(ra.plans(), rb.plans());
  EXPECT_EQ(ra.plan().waypoints_ego, rb.plan().waypoints_ego);
  EXPECT_EQ(a.robot_xy().x, b.robot_xy().x);
  EXPECT_EQ(ra.episode_reward(), rb.episode_reward());
  EXPECT_EQ(ra.obstacle_points().size(), rb.obstacle_points().size());
}

}  // namespace
}  // namespace semdp
