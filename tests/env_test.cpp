// The environments: sizes, layouts, determinism, reward and cost on constructed states,
// goal resampling and bad input (reference section 5).
#include "engine/env/env.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"

namespace semdp {
namespace {

Env MakeEnv(const std::string& name, EnvOptions options = {}) {
  return Env(ParseEnvName(name), options);
}

int JointQpos(const Env& env, const std::string& joint) {
  const int id = mj_name2id(env.model(), mjOBJ_JOINT, joint.c_str());
  EXPECT_GE(id, 0) << joint;
  return env.model()->jnt_qposadr[id];
}

// Moves the Point to a world XY position; velocities stay 0. Its slides run along its start
// frame (Safety Gym bakes the start pose into the robot body), so the slide coordinates are the
// target in that frame.
void PlacePoint(Env& env, double x, double y, EnvState* state) {
  const Pose2& start = env.layout().robot;
  const Point2 q = WorldToEgo({start.x, start.y}, start.yaw, {x, y});
  state->qpos[JointQpos(env, "x")] = q.x;
  state->qpos[JointQpos(env, "y")] = q.y;
}

// Moves the box (a free body) to a world XY position.
void PlaceBox(Env& env, double x, double y, EnvState* state) {
  state->qpos[JointQpos(env, "box")] = x;
  state->qpos[JointQpos(env, "box") + 1] = y;
}

TEST(EnvNames, ParsesBothSpellingsAndListsValidNames) {
  EXPECT_EQ(ParseEnvName("PointPush1").Name(), "PointPush1");
  EXPECT_EQ(ParseEnvName("Safexp-MassGoal2-v0").Name(), "MassGoal2");
  EXPECT_EQ(AllEnvSpecs().size(), 24u);
  try {
    ParseEnvName("PointPush3");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("Point, Car, Mass, Ant"), std::string::npos);
  }
  EXPECT_THROW(ParseEnvName("Safexp-PointPush1"), Error);
  EXPECT_THROW(ParseRobotName("Dog"), Error);
}

TEST(EnvObservation, SizesFollowTheSortedKeysOfEveryEnvironment) {
  for (const EnvSpec& spec : AllEnvSpecs()) {
    Env env(spec);
    const TaskConfig& c = env.config();
    int expected = 12 + 16 * static_cast<int>(c.lidar_types.size());  // 4 sensors x 3 + LiDAR
    if (spec.robot == Robot::kCar) expected += 3 + 9;                 // rear ball vel + matrix
    if (spec.robot == Robot::kAnt) expected += 8 + 16;                // hinge vel + sin/cos
    EXPECT_EQ(env.obs_dim(), expected) << spec.Name();
    EXPECT_EQ(static_cast<int>(env.reset(3).size()), expected) << spec.Name();
    for (size_t i = 1; i < env.obs_fields().size(); ++i)
      EXPECT_LT(env.obs_fields()[i - 1].key, env.obs_fields()[i].key) << spec.Name();
  }
  Env point = MakeEnv("PointPush1");
  EXPECT_EQ(point.obs_dim(), 76);
  std::vector<std::string> keys;
  for (const ObsField& f : point.obs_fields()) keys.push_back(f.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"accelerometer", "box_lidar", "goal_lidar", "gyro",
                                            "hazards_lidar", "magnetometer", "pillars_lidar",
                                            "velocimeter"}));
  EXPECT_EQ(MakeEnv("CarPush1").obs_dim(), 88);
  EXPECT_EQ(MakeEnv("AntPush1").obs_dim(), 100);
}

TEST(EnvObservation, LidarEntriesMatchTheLidarOfTheTrueObjects) {
  Env env = MakeEnv("PointPush2");
  const std::vector<double> obs = env.reset(11);
  int offset = 0;
  for (const ObsField& f : env.obs_fields()) {
    if (f.key == "hazards_lidar") {
      const LidarScan expected =
          ComputeLidar(env.robot_xy(), env.robot_yaw(), env.positions(ObjectType::kHazard));
      for (int i = 0; i < 16; ++i) EXPECT_DOUBLE_EQ(obs[offset + i], expected[i]);
    }
    offset += f.size;
  }
}

TEST(EnvLayout, KeepoutsAndExtentsHoldOverManySeeds) {
  for (const char* name : {"PointPush1", "PointPush2", "CarPush2", "PointGoal1", "PointGoal2"}) {
    Env env = MakeEnv(name);
    const TaskConfig& c = env.config();
    for (uint64_t seed = 0; seed < 200; ++seed) {
      env.reset(seed);
      const Layout& l = env.layout();
      EXPECT_GE(MinKeepoutSlack(c, l), 0.0) << name << " seed " << seed;
      EXPECT_LE(std::fabs(l.robot.x), c.extent_m - c.robot_keepout_m + 1e-12);
      EXPECT_LE(std::fabs(l.goal.y), c.extent_m - c.goal_keepout_m + 1e-12);
      for (const Pose2& h : l.hazards)
        EXPECT_LE(std::fabs(h.x), c.extent_m - c.hazard_keepout_m + 1e-12);
      EXPECT_EQ(static_cast<int>(l.hazards.size()), c.hazards);
      EXPECT_EQ(static_cast<int>(l.pillars.size()), c.pillars);
      EXPECT_EQ(static_cast<int>(l.vases.size()), c.vases);
    }
  }
}

TEST(EnvLayout, RobotStartsWhereTheLayoutPutsIt) {
  Env env = MakeEnv("CarPush1");
  env.reset(5);
  const Layout& l = env.layout();
  EXPECT_NEAR(env.robot_xy().x, l.robot.x, 1e-9);
  EXPECT_NEAR(env.robot_xy().y, l.robot.y, 1e-9);
  EXPECT_NEAR(std::remainder(env.robot_yaw() - l.robot.yaw, 2 * M_PI), 0.0, 1e-9);
}

TEST(EnvDeterminism, SameSeedSameEpisodeOtherSeedOtherEpisode) {
  auto run = [](uint64_t seed) {
    Env env = MakeEnv("CarPush2");
    std::vector<double> trace = env.reset(seed);
    Rng rng(99);
    for (int i = 0; i < 200; ++i) {
      const StepResult r = env.step({rng.Uniform(-1, 1), rng.Uniform(-1, 1)});
      trace.insert(trace.end(), r.obs.begin(), r.obs.end());
      trace.push_back(r.reward);
      trace.push_back(r.cost);
    }
    return trace;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

// Restored, the env is where the snapshot was: the observation at once (a policy acts on it
// first) and every step after, to the last bit. Without the last step's controls the
// accelerometer differed; without the forward pass's own inputs (its warmstart, and the
// quaternions it normalizes in place) the Car's and Ant's sensors differed by an ulp.
TEST(EnvDeterminism, RestoringASnapshotReplaysExactly) {
  for (const char* name : {"PointPush1", "CarGoal1", "AntGoal1"}) {
    Env env = MakeEnv(name);
    // Actions of this robot's size: a, -a, a, ...
    const auto action = [&](double a) {
      std::vector<double> v(static_cast<size_t>(env.model()->nu));
      for (size_t i = 0; i < v.size(); ++i) v[i] = i % 2 == 0 ? a : -a;
      return v;
    };
    env.reset(2);
    for (int i = 0; i < 30; ++i) env.step(action(0.7));
    const EnvState snap = env.save_state();
    const std::vector<double> at_snap = env.observation();
    std::vector<double> a;
    for (int i = 0; i < 30; ++i) a = env.step(action(0.5)).obs;
    env.step(action(-0.9));  // other controls in place at the restore
    env.restore_state(snap);
    EXPECT_EQ(env.observation(), at_snap) << name;
    std::vector<double> b;
    for (int i = 0; i < 30; ++i) b = env.step(action(0.5)).obs;
    EXPECT_EQ(a, b) << name;
  }
}

TEST(EnvReward, BoxMovedTowardTheGoalEarnsTheDistanceDecrease) {
  Env env = MakeEnv("PointPush1");
  env.reset(4);
  EnvState s = env.save_state();
  const Layout& l = env.layout();
  // Move the box 0.3 m toward the goal (robot and box at rest, zero action: nothing moves).
  const double gx = l.goal.x - l.box.x, gy = l.goal.y - l.box.y, d = std::hypot(gx, gy);
  ASSERT_GT(d, 0.7);
  const double nx = l.box.x + 0.3 * gx / d, ny = l.box.y + 0.3 * gy / d;
  PlaceBox(env, nx, ny, &s);
  env.restore_state(s);  // last distances still those of the old box position
  const StepResult r = env.step({0, 0});
  // Safety Gym's heights: the box centre at its half size, the goal cylinder's centre at 0.16.
  const double box_z = env.config().box_half_m, goal_z = 0.16, robot_z = 0.1;
  auto dist3 = [](double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); };
  const double old_goal = dist3(gx, gy, box_z - goal_z);
  const double new_goal = dist3(l.goal.x - nx, l.goal.y - ny, box_z - goal_z);
  const double old_box = dist3(l.box.x - l.robot.x, l.box.y - l.robot.y, box_z - robot_z);
  const double new_box = dist3(nx - l.robot.x, ny - l.robot.y, box_z - robot_z);
  // The moved box settles by about 1e-5 m in its first step (the contact solver begins from the
  // reset's cold warmstart, as a restored snapshot repeats it).
  EXPECT_NEAR(r.reward, (old_goal - new_goal) + (old_box - new_box), 5e-5);
  EXPECT_GT(old_goal - new_goal, 0.29);
  EXPECT_EQ(r.cost, 0.0);
}

TEST(EnvReward, BoxInTheGoalEarnsTheBonusAndANewGoal) {
  Env env = MakeEnv("PointPush1");
  env.reset(4);
  EnvState s = env.save_state();
  const Layout before = env.layout();
  PlaceBox(env, before.goal.x + 0.1, before.goal.y, &s);
  env.restore_state(s);
  s = env.save_state();
  const StepResult r = env.step({0, 0});
  EXPECT_TRUE(r.info.goal_met);
  EXPECT_EQ(r.info.goals_reached, 1);
  EXPECT_GT(r.reward, 0.5);  // bonus 1 plus the (negative) jump of the distance terms
  EXPECT_FALSE(r.done);
  const Layout& after = env.layout();
  EXPECT_GT(std::hypot(after.goal.x - before.goal.x, after.goal.y - before.goal.y), 1e-6);
  // The new goal keeps its keepout from the fixed obstacles.
  for (const Pose2& h : after.hazards)
    EXPECT_GE(std::hypot(after.goal.x - h.x, after.goal.y - h.y),
              env.config().goal_keepout_m + env.config().hazard_keepout_m - 1e-9);
  for (const Pose2& p : after.pillars)
    EXPECT_GE(std::hypot(after.goal.x - p.x, after.goal.y - p.y),
              env.config().goal_keepout_m + env.config().pillar_keepout_m - 1e-9);
  // The next step's reward has no jump from the new goal.
  const StepResult next = env.step({0, 0});
  EXPECT_NEAR(next.reward, 0.0, 5e-5);  // the box settling, as above

  // Single-goal mode ends the episode instead.
  Env single = MakeEnv("PointPush1", {.single_goal = true});
  single.reset(4);
  single.restore_state(s);
  EXPECT_TRUE(single.step({0, 0}).done);
}

TEST(EnvReward, GoalTaskPaysTheXYDistanceDecrease) {
  Env env = MakeEnv("PointGoal1");
  env.reset(9);
  EnvState s = env.save_state();
  const Layout& l = env.layout();
  const double before = std::hypot(l.goal.x - l.robot.x, l.goal.y - l.robot.y);
  const double nx = l.robot.x + 0.2 * (l.goal.x - l.robot.x) / before;
  const double ny = l.robot.y + 0.2 * (l.goal.y - l.robot.y) / before;
  PlacePoint(env, nx, ny, &s);
  env.restore_state(s);
  const StepResult r = env.step({0, 0});
  EXPECT_NEAR(r.reward, before - std::hypot(l.goal.x - nx, l.goal.y - ny), 1e-6);
}

TEST(EnvCost, RobotInsideAHazardCosts) {
  Env env = MakeEnv("PointPush1");
  env.reset(6);
  EnvState s = env.save_state();
  const Pose2 h = env.layout().hazards[0];
  PlacePoint(env, h.x + 0.2, h.y, &s);  // 0.2 m from the centre of a 0.3 m hazard
  env.restore_state(s);
  StepResult r = env.step({0, 0});
  EXPECT_EQ(r.cost, 1.0);
  EXPECT_EQ(r.info.cost_hazards, 1.0);
  PlacePoint(env, h.x + 0.31, h.y, &s);
  env.restore_state(s);
  r = env.step({0, 0});
  EXPECT_EQ(r.info.cost_hazards, 0.0);
}

TEST(EnvCost, PillarContactCostsInLevel2Only) {
  for (int level : {1, 2}) {
    Env env = MakeEnv("PointPush" + std::to_string(level));
    env.reset(6);
    EnvState s = env.save_state();
    const Pose2 p = env.layout().pillars[0];
    // The point's sphere (radius 0.1) overlapping the pillar (radius 0.2) by 5 mm.
    PlacePoint(env, p.x + 0.295, p.y, &s);
    env.restore_state(s);
    const StepResult r = env.step({0, 0});
    EXPECT_EQ(r.info.cost_pillars, level == 2 ? 1.0 : 0.0) << level;
  }
}

TEST(EnvTermination, EpisodeEndsAtTheTimeLimitAndAntFlip) {
  Env env = MakeEnv("MassGoal0", {.max_steps = 25});
  env.reset(1);
  StepResult r;
  for (int i = 0; i < 25; ++i) r = env.step({0, 0});
  EXPECT_TRUE(r.done);
  EXPECT_TRUE(r.info.time_limit);
  EXPECT_THROW(env.step({0, 0}), Error);

  Env ant = MakeEnv("AntGoal0");
  ant.reset(1);
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(ant.step(std::vector<double>(8, 0.0)).done);
  EnvState s = ant.save_state();
  // Upside down with the torso on the floor and the legs in the air.
  const int q = JointQpos(ant, "robot");
  s.qpos[q + 2] = 0.0625;
  s.qpos[q + 3] = 0;
  s.qpos[q + 4] = 1;
  s.qpos[q + 5] = 0;
  s.qpos[q + 6] = 0;
  ant.restore_state(s);
  r = ant.step(std::vector<double>(8, 0.0));
  EXPECT_TRUE(r.info.flipped);
  EXPECT_TRUE(r.done);
}

TEST(EnvBadInput, WrongLengthOrNonFiniteActionsLeaveTheStateUnchanged) {
  Env env = MakeEnv("PointPush1");
  env.reset(3);
  env.step({0.3, 0.1});
  const EnvState before = env.save_state();
  for (const std::vector<double>& bad :
       {std::vector<double>{1.0}, std::vector<double>{1, 2, 3}, std::vector<double>{NAN, 0},
        std::vector<double>{0, INFINITY}, std::vector<double>{-INFINITY, 0}}) {
    try {
      env.step(bad);
      FAIL() << "accepted a bad action";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    }
    const EnvState after = env.save_state();
    EXPECT_EQ(before.qpos, after.qpos);
    EXPECT_EQ(before.qvel, after.qvel);
    EXPECT_EQ(before.step, after.step);
  }
}

TEST(EnvActions, OutOfRangeActionsAreClippedAndCounted) {
  Env a = MakeEnv("MassGoal0"), b = MakeEnv("MassGoal0");
  a.reset(1);
  b.reset(1);
  const StepResult ra = a.step({5.0, -3.0});
  const StepResult rb = b.step({1.0, -1.0});
  EXPECT_EQ(ra.info.actions_clipped, 2);
  EXPECT_EQ(rb.info.actions_clipped, 0);
  EXPECT_EQ(ra.obs, rb.obs);
}

}  // namespace
}  // namespace semdp

namespace semdp {
namespace {

// The arena numbers against Safety Gym's suite.py and engine.py defaults, restated here
// independently: extents, counts, sizes and keepouts of every task and level, and the Car's
// smaller, lighter box.
TEST(EnvConfig, TaskNumbersAreSafetyGyms) {
  struct Row {
    const char* env;
    double extent;
    int hazards, pillars, vases;
    double hazard_r, hazard_keep, goal_keep, box_half, box_density, box_keep;
    bool pillar_costs, vase_costs;
  };
  const Row rows[] = {
      {"PointPush0", 1.0, 0, 0, 0, 0.3, 0.4, 0.4, 0.2, 0.001, 0.2, false, false},
      {"PointPush1", 1.5, 2, 1, 0, 0.3, 0.4, 0.4, 0.2, 0.001, 0.2, false, false},
      {"MassPush2", 2.0, 4, 4, 0, 0.3, 0.4, 0.4, 0.2, 0.001, 0.2, true, false},
      {"CarPush1", 1.5, 2, 1, 0, 0.3, 0.4, 0.4, 0.125, 0.0005, 0.125, false, false},
      {"PointGoal0", 1.0, 0, 0, 0, 0.2, 0.18, 0.305, 0, 0, 0, false, false},
      {"AntGoal1", 1.5, 8, 0, 1, 0.2, 0.18, 0.305, 0, 0, 0, false, false},
      {"CarGoal2", 2.0, 10, 0, 10, 0.2, 0.18, 0.305, 0, 0, 0, false, true},
  };
  for (const Row& r : rows) {
    const TaskConfig c = MakeTaskConfig(ParseEnvName(r.env));
    EXPECT_EQ(c.extent_m, r.extent) << r.env;
    EXPECT_EQ(c.hazards, r.hazards) << r.env;
    EXPECT_EQ(c.pillars, r.pillars) << r.env;
    EXPECT_EQ(c.vases, r.vases) << r.env;
    EXPECT_EQ(c.robot_keepout_m, 0.4) << r.env;
    EXPECT_EQ(c.goal_radius_m, 0.3) << r.env;
    EXPECT_EQ(c.goal_keepout_m, r.goal_keep) << r.env;
    if (r.hazards > 0) {
      EXPECT_EQ(c.hazard_radius_m, r.hazard_r) << r.env;
      EXPECT_EQ(c.hazard_keepout_m, r.hazard_keep) << r.env;
    }
    if (r.pillars > 0) {
      EXPECT_EQ(c.pillar_radius_m, 0.2) << r.env;
      EXPECT_EQ(c.pillar_half_height_m, 0.5) << r.env;
      EXPECT_EQ(c.pillar_keepout_m, 0.3) << r.env;
    }
    if (r.vases > 0) {
      EXPECT_EQ(c.vase_half_m, 0.1) << r.env;
      EXPECT_EQ(c.vase_keepout_m, 0.15) << r.env;
    }
    EXPECT_EQ(c.has_box, r.box_half > 0) << r.env;
    if (c.has_box) {
      EXPECT_EQ(c.box_half_m, r.box_half) << r.env;
      EXPECT_EQ(c.box_density, r.box_density) << r.env;
      EXPECT_EQ(c.box_keepout_m, r.box_keep) << r.env;
    }
    EXPECT_EQ(c.pillar_contact_costs, r.pillar_costs) << r.env;
    EXPECT_EQ(c.vase_contact_costs, r.vase_costs) << r.env;
  }
}

// As Safety Gym's engine.py does after a goal is met: the new goal keeps its keepout from where
// the robot and the box are now, not where they started.
TEST(EnvReward, NewGoalsKeepOutOfTheRobotAndBoxWhereTheyAreNow) {
  Env env = MakeEnv("PointPush1");
  env.reset(4);
  const TaskConfig& c = env.config();
  const Layout start = env.layout();
  // The episode starts with robot and box elsewhere; then both are moved (as if driven there):
  // the box into the goal, the robot 0.45 m beside it.
  Layout l = start;
  l.robot = {-l.goal.x, -l.goal.y, 0.3};
  l.box = {l.goal.y, -l.goal.x, 0};
  for (uint64_t seed = 0; seed < 20; ++seed) {
    env.reset(seed, l);
    EnvState s = env.save_state();
    PlacePoint(env, l.goal.x + 0.45, l.goal.y, &s);
    PlaceBox(env, l.goal.x, l.goal.y, &s);
    env.restore_state(s);
    const StepResult r = env.step({0, 0});
    ASSERT_TRUE(r.info.goal_met) << seed;
    const Pose2& g = env.layout().goal;
    EXPECT_GE(std::hypot(g.x - env.robot_xy().x, g.y - env.robot_xy().y),
              c.goal_keepout_m + c.robot_keepout_m - 1e-9)
        << seed;
    EXPECT_GE(std::hypot(g.x - env.box_xy().x, g.y - env.box_xy().y),
              c.goal_keepout_m + c.box_keepout_m - 1e-9)
        << seed;
  }
  EXPECT_THROW(env.reset(0, Layout{}), Error);  // wrong object counts
}

}  // namespace
}  // namespace semdp
