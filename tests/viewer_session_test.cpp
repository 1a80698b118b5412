// The viewer's session without a window: keys, single and high-level steps, the what-if drag
// and its cancel, scrubbing, switching environments, bad controls, the persisted settings and
// the script's key names. The reference for the loop itself is a plain SemdpRunner with the
// same seed and policy: the session, which plans on a worker thread, must give the same episode.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "engine/learn/make_episode_driver.h"
#include "engine/learn/raw_action_runner.h"
#include "engine/learn/sac_policies.h"
#include "test_util.h"
#include "ui/session/input_script.h"
#include "ui/session/persisted_settings.h"
#include "ui/session/viewer_session.h"

namespace semdp::ui {
namespace {

// Waits for the worker's plans (bounded), then runs one frame.
void Frame(ViewerSession* s) {
  for (int i = 0; i < 20000 && s->planning(); ++i) {
    s->Update(false);
    if (s->planning()) std::this_thread::sleep_for(std::chrono::microseconds(250));
  }
  ASSERT_FALSE(s->planning()) << "a plan took more than 5 s";
  s->Update(true);
}

// Frames until `done` holds (at most `limit`).
template <typename Done>
void FramesUntil(ViewerSession* s, Done done, int limit = 500) {
  for (int i = 0; i < limit && !done(); ++i) Frame(s);
}

// High-level steps (k = 10 env steps each) while paused, until env step `step`.
void StepHighTo(ViewerSession* s, int step) {
  for (int i = s->env().step_count(); i < step; i += kEnvStepsPerHighStep)
    s->Key(ViewerKey::kStepHigh);
  FramesUntil(s, [&] { return s->env().step_count() == step; });
  ASSERT_EQ(s->env().step_count(), step);
}

SessionConfig Config(const std::string& env, uint64_t seed) {
  SessionConfig c;
  c.env = env;
  c.seed = seed;
  c.policy = "scripted";
  return c;
}

// A SAC-Lagrangian actor kept in the repository (PointPush1, 2e6 env steps).
std::string kBaseline() {
  return ProjectRoot() + "/results/PointPush1-saclag-run-seed0/actor_0002000000.bin";
}

TEST(ViewerKeys, EveryNameParsesBackToItsKey) {
  for (ViewerKey k :
       {ViewerKey::kPause, ViewerKey::kStepEnv, ViewerKey::kStepHigh, ViewerKey::kReset,
        ViewerKey::kCommit, ViewerKey::kCancel, ViewerKey::kHelp, ViewerKey::kTopCamera,
        ViewerKey::kFollowCamera, ViewerKey::kToggleLeft, ViewerKey::kToggleRight})
    EXPECT_EQ(ParseViewerKey(ViewerKeyName(k)), k) << ViewerKeyName(k);
  EXPECT_FALSE(ParseViewerKey("Space"));
  EXPECT_FALSE(ParseViewerKey(""));
  const std::vector<InputEvent> e = ParseInputScript("2 key tab\n1 key shift+tab\n", "s.txt");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].key, ViewerKey::kToggleRight);  // sorted by frame
  EXPECT_EQ(e[1].key, ViewerKey::kToggleLeft);
  try {
    ParseInputScript("1 key wiggle\n", "s.txt");
    FAIL() << "an unknown key was accepted";
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(err.what()).find("s.txt:1: unknown key 'wiggle' (valid: space,"),
              std::string::npos)
        << err.what();
  }
}

// Paused, the right key is one env step and n is k = 10 of them; the session plays exactly
// the episode a plain runner plays with the same policy and seed.
TEST(ViewerSession, StepsWhilePausedFollowTheSameEpisodeAsThePlainLoop) {
  ViewerSession s(Config("PointGoal1", 7));
  s.Key(ViewerKey::kPause);
  ASSERT_TRUE(s.paused());
  Frame(&s);
  EXPECT_EQ(s.env().step_count(), 0);
  EXPECT_TRUE(s.runner()->has_plan());  // the first plan shows before the robot moves
  s.Key(ViewerKey::kStepEnv);
  FramesUntil(&s, [&] { return s.env().step_count() == 1; });
  EXPECT_EQ(s.env().step_count(), 1);
  for (int i = 0; i < 3; ++i) Frame(&s);
  EXPECT_EQ(s.env().step_count(), 1) << "paused, nothing more ran";
  s.Key(ViewerKey::kStepHigh);
  s.Key(ViewerKey::kStepHigh);
  FramesUntil(&s, [&] { return s.env().step_count() == 21; });
  for (int i = 0; i < 3; ++i) Frame(&s);
  EXPECT_EQ(s.env().step_count(), 21);

  Env env(ParseEnvName("PointGoal1"));
  auto policy = learn::MakeAnySubgoalPolicy("scripted", 7, "PointGoal1");
  LoopSettings loop;
  loop.load_follower = learn::LoadLearnedFollower;
  SemdpRunner runner(&env, policy.get(), loop);
  runner.Reset(7);
  for (int i = 0; i < 21; ++i) runner.Step();
  EXPECT_EQ(env.robot_xy().x, s.env().robot_xy().x);
  EXPECT_EQ(env.robot_xy().y, s.env().robot_xy().y);
  EXPECT_EQ(runner.episode_reward(), s.runner()->episode_reward());
  EXPECT_EQ(runner.plans(), s.runner()->plans());
  EXPECT_EQ(s.FrameLog().Get("method").AsString(), "semdp");
  EXPECT_EQ(s.driver().recorded_steps(), 22);  // steps 0..21
  EXPECT_EQ(s.history().reward_sum.size(), 21u);
}

// A drag while paused is a what-if: the subgoal follows the pointer, the simulation waits even
// when running again, Escape puts the subgoal back, Enter commits.
TEST(ViewerSession, WhatIfDragWaitsAndEscapeRestoresTheSubgoal) {
  ViewerSession s(Config("PointGoal1", 3));
  s.Key(ViewerKey::kPause);
  Frame(&s);
  const Vec2 before = s.runner()->plan().subgoal_world;
  const Vec2 robot(s.env().robot_xy().x, s.env().robot_xy().y);
  const Vec2 pointer = robot + Vec2(0.8, 0.3);  // within the policy's 2 m: not clipped
  s.BeginDrag(robot + Vec2(0.4, 0.1));
  s.DragTo(pointer);
  s.EndDrag();
  EXPECT_TRUE(s.previewing());
  EXPECT_EQ(s.policy_name(), "mouse");
  Frame(&s);
  ASSERT_TRUE(s.mouse_target().has_value());
  EXPECT_NEAR(s.runner()->plan().subgoal_world.x(), pointer.x(), 1e-6);
  EXPECT_NEAR(s.runner()->plan().subgoal_world.y(), pointer.y(), 1e-6);
  s.Key(ViewerKey::kPause);  // running, but the preview holds the simulation
  for (int i = 0; i < 5; ++i) Frame(&s);
  EXPECT_EQ(s.env().step_count(), 0);
  s.Key(ViewerKey::kCancel);
  Frame(&s);
  EXPECT_FALSE(s.previewing());
  EXPECT_NEAR(s.runner()->plan().subgoal_world.x(), before.x(), 1e-3);
  EXPECT_NEAR(s.runner()->plan().subgoal_world.y(), before.y(), 1e-3);
  // A new drag, committed: the loop runs on with it.
  s.Key(ViewerKey::kPause);
  Frame(&s);
  s.BeginDrag(pointer);
  s.EndDrag();
  s.Key(ViewerKey::kCommit);
  s.Key(ViewerKey::kPause);
  FramesUntil(&s, [&] { return s.env().step_count() >= 5; });
  EXPECT_GE(s.env().step_count(), 5);
}

// Scrubbing back restores the recorded step exactly, and the future repeats.
TEST(ViewerSession, ScrubbingRestoresTheStepAndTheFutureRepeats) {
  ViewerSession s(Config("PointPush1", 11));
  s.Key(ViewerKey::kPause);
  StepHighTo(&s, 30);
  const Point2 at12 = [&] {
    ViewerSession probe(Config("PointPush1", 11));  // the same episode, stopped at step 12
    probe.Key(ViewerKey::kPause);
    for (int i = 0; i < 12; ++i) probe.Key(ViewerKey::kStepEnv);
    FramesUntil(&probe, [&] { return probe.env().step_count() == 12; });
    return probe.env().robot_xy();
  }();
  const Point2 at30 = s.env().robot_xy();
  const double reward30 = s.runner()->episode_reward();
  s.ScrubTo(12);
  EXPECT_TRUE(s.paused());
  EXPECT_EQ(s.env().step_count(), 12);
  EXPECT_EQ(s.env().robot_xy().x, at12.x);
  EXPECT_EQ(s.env().robot_xy().y, at12.y);
  EXPECT_EQ(s.history().reward_sum.size(), 12u);
  for (int i = 0; i < 18; ++i) s.Key(ViewerKey::kStepEnv);
  FramesUntil(&s, [&] { return s.env().step_count() == 30; });
  EXPECT_EQ(s.env().robot_xy().x, at30.x);
  EXPECT_EQ(s.env().robot_xy().y, at30.y);
  EXPECT_EQ(s.runner()->episode_reward(), reward30);
  s.ScrubTo(1000000);  // past the end: the last recorded step
  EXPECT_EQ(s.env().step_count(), 30);

  // A trained policy acts on the observation at a high-level step: scrubbed back to one, it
  // picks the same subgoal again (the accelerometer it reads is restored to the last bit).
  SessionConfig trained = Config("PointPush1", 11);
  trained.policy = AssetPath("policies/PointPush1-semdp-9M-seed0.bin");
  ViewerSession t(trained);
  t.Key(ViewerKey::kPause);
  StepHighTo(&t, 40);
  const Point2 t40 = t.env().robot_xy();
  const Vec2 subgoal40 = t.runner()->plan().subgoal_world;
  t.ScrubTo(20);
  StepHighTo(&t, 40);
  EXPECT_EQ(t.runner()->plan().subgoal_world.x(), subgoal40.x());
  EXPECT_EQ(t.env().robot_xy().x, t40.x);
  EXPECT_EQ(t.env().robot_xy().y, t40.y);
}

// Another subgoal policy picked mid-episode goes on from the current step with the episode so
// far: its sums, its plots and its timeline, which still scrubs back before the switch.
TEST(ViewerSession, APolicyPickedMidEpisodeGoesOnWithTheEpisodeSoFar) {
  ViewerSession s(Config("PointPush1", 11));
  s.Key(ViewerKey::kPause);
  StepHighTo(&s, 30);
  const double reward30 = s.runner()->episode_reward();
  const int plans30 = s.runner()->plans();
  ASSERT_NE(reward30, 0);
  s.SwitchPolicy("random");
  Frame(&s);
  EXPECT_EQ(s.env().step_count(), 30);
  EXPECT_EQ(s.driver().label(), "random");
  EXPECT_EQ(s.runner()->episode_reward(), reward30);
  EXPECT_EQ(s.runner()->plans(), plans30 + 1);  // its own subgoal from here
  EXPECT_EQ(s.history().reward_sum.size(), 30u);
  EXPECT_EQ(s.driver().recorded_steps(), 31);
  StepHighTo(&s, 40);
  EXPECT_EQ(s.history().reward_sum.size(), 40u);
  s.ScrubTo(12);
  EXPECT_EQ(s.env().step_count(), 12);
  EXPECT_EQ(s.history().reward_sum.size(), 12u);
}

// A baseline's checkpoint drives the env on raw actions: the episode a plain RawActionRunner
// plays with the same seed, scrubbed back and repeated exactly, with no plan, no drag and no
// comparison; picked again it goes on; switching to the loop and back starts the episode again;
// another environment keeps the baseline when it is that environment's.
TEST(ViewerSession, ABaselineDrivesTheEnvOnRawActionsAndScrubs) {
  SessionConfig config = Config("PointPush1", 3);
  config.policy = kBaseline();
  ViewerSession s(config);
  ASSERT_EQ(s.runner(), nullptr);
  EXPECT_EQ(s.driver().method(), "sac-lagrangian");
  EXPECT_EQ(s.driver().label().rfind("sac-lagrangian ", 0), 0u) << s.driver().label();
  EXPECT_EQ(s.driver().recorded_steps(), 1);
  EXPECT_FALSE(s.planning());
  s.Set("speed", "40");
  FramesUntil(&s, [&] { return s.env().step_count() >= 200; });
  s.Key(ViewerKey::kPause);
  ASSERT_EQ(s.env().step_count(), 200);

  Env env(ParseEnvName("PointPush1"));
  learn::RawActionRunner plain(&env, kBaseline());
  plain.Reset(3);
  std::vector<Point2> xy = {env.robot_xy()};
  for (int i = 0; i < 200; ++i) plain.Step(), xy.push_back(env.robot_xy());
  EXPECT_EQ(s.env().robot_xy().x, xy[200].x);
  EXPECT_EQ(s.env().robot_xy().y, xy[200].y);
  EXPECT_EQ(s.driver().episode_reward(), plain.episode_reward());
  EXPECT_EQ(s.driver().recorded_steps(), 201);
  ASSERT_EQ(s.history().reward_sum.size(), 200u);
  EXPECT_EQ(s.history().reward_sum.back(), static_cast<float>(plain.episode_reward()));
  EXPECT_TRUE(s.history().plan_lambda.empty());
  const Json line = s.FrameLog();
  EXPECT_EQ(line.Get("method").AsString(), "sac-lagrangian");
  EXPECT_EQ(line.Get("plans").AsNumber(), 0);
  EXPECT_FALSE(line.Has("lambda"));

  s.ScrubTo(50);
  EXPECT_EQ(s.env().step_count(), 50);
  EXPECT_EQ(s.env().robot_xy().x, xy[50].x);
  EXPECT_EQ(s.history().reward_sum.size(), 50u);
  for (int i = 0; i < 150; ++i) s.Key(ViewerKey::kStepEnv);
  FramesUntil(&s, [&] { return s.env().step_count() == 200; });
  EXPECT_EQ(s.env().robot_xy().x, xy[200].x);
  EXPECT_EQ(s.env().robot_xy().y, xy[200].y);
  EXPECT_EQ(s.driver().episode_reward(), plain.episode_reward());

  // A baseline picked again (or another one) goes on from here.
  s.SwitchPolicy(kBaseline());
  EXPECT_EQ(s.env().step_count(), 200);
  EXPECT_EQ(s.driver().episode_reward(), plain.episode_reward());
  EXPECT_EQ(s.driver().recorded_steps(), 201);
  EXPECT_EQ(s.history().reward_sum.size(), 200u);

  // It picks actions, not subgoals: a drag is refused with a message, and there is no plan to
  // compare.
  s.BeginDrag(Vec2(0.5, 0.5));
  EXPECT_FALSE(s.drag().active);
  EXPECT_NE(s.error().find("picks raw actions, not subgoals"), std::string::npos) << s.error();
  s.CompareSolvers();
  EXPECT_EQ(s.comparison().waiting, 0);
  EXPECT_EQ(s.env().step_count(), 200);

  // The loop again: the episode starts again with a plan; then the baseline, from its start.
  s.SwitchPolicy("scripted");
  EXPECT_NE(s.runner(), nullptr);
  EXPECT_EQ(s.env().step_count(), 0);
  Frame(&s);
  EXPECT_TRUE(s.runner()->has_plan());
  s.SwitchPolicy(kBaseline());
  ASSERT_EQ(s.runner(), nullptr);
  EXPECT_EQ(s.env().step_count(), 0);
  EXPECT_EQ(s.driver().recorded_steps(), 1);
  EXPECT_EQ(s.history().reward_sum.size(), 0u);

  // The same environment again keeps it; another takes the scripted subgoals.
  s.AdoptEnv(s.PrepareEnv("PointPush1"));
  ASSERT_EQ(s.runner(), nullptr);
  EXPECT_EQ(&s.driver().env(), &s.env());
  s.AdoptEnv(s.PrepareEnv("PointGoal1"));
  EXPECT_NE(s.runner(), nullptr);
  EXPECT_EQ(s.policy_name(), "scripted");
  Frame(&s);
  EXPECT_TRUE(s.runner()->has_plan());
}

TEST(ViewerSession, ControlsChangeTheNextPlanAndBadValuesChangeNothing) {
  ViewerSession s(Config("PointGoal1", 0));
  s.Key(ViewerKey::kPause);
  Frame(&s);
  s.Set("eps", "0.3");
  s.Set("waypoints", "12");
  Frame(&s);
  EXPECT_EQ(s.runner()->problem().eps_m, 0.3);
  EXPECT_EQ(s.runner()->plan().waypoints_world.size(), 12u);
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, std::string>>{{"waypoints", "1000000000"},
                                                        {"iterations", "-3"},
                                                        {"eps", "nan"},
                                                        {"eps", "-1"},
                                                        {"iterations", "2.5"},
                                                        {"d_min", "7"},
                                                        {"solver", "newton"},
                                                        {"time_limit", "100"},
                                                        {"nope", "1"},
                                                        {"policy", "/no/such/checkpoint.bin"}}) {
    try {
      s.Set(name, value);
      ADD_FAILURE() << name << " " << value << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput) << name;
    }
  }
  EXPECT_EQ(s.loop().eps_m, 0.3);
  EXPECT_EQ(s.loop().waypoints, 12);
  EXPECT_EQ(s.policy_name(), "scripted");
}

// Another environment is built whole before it replaces the old one.
TEST(ViewerSession, SwitchingEnvironmentBuildsFirstAndABadNameChangesNothing) {
  ViewerSession s(Config("PointGoal1", 0));
  s.Key(ViewerKey::kPause);
  for (int i = 0; i < 5; ++i) s.Key(ViewerKey::kStepEnv);
  FramesUntil(&s, [&] { return s.env().step_count() == 5; });
  EXPECT_THROW(s.PrepareEnv("PointGoal9"), Error);
  EXPECT_EQ(s.env().name(), "PointGoal1");
  EXPECT_EQ(s.env().step_count(), 5);
  s.AdoptEnv(s.PrepareEnv("CarPush2"));
  EXPECT_EQ(s.env().name(), "CarPush2");
  EXPECT_EQ(s.env().step_count(), 0);
  EXPECT_EQ(s.driver().recorded_steps(), 1);
  Frame(&s);
  EXPECT_TRUE(s.runner()->has_plan());
  // The subgoal choices follow the environment: the built-in ones, then the policies shipped
  // for it (here: every assets/policies/CarPush2-*.bin, listed independently), each labelled
  // by its file name.
  const std::vector<std::string> builtin = {"mouse", "scripted", "random"};
  std::vector<std::string> want_labels;
  for (const auto& entry : std::filesystem::directory_iterator(AssetPath("policies"))) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("CarPush2-", 0) == 0 && entry.path().extension() == ".bin")
      want_labels.push_back(name);
  }
  ASSERT_EQ(s.policy_choices().size(), builtin.size() + want_labels.size());
  EXPECT_EQ(std::vector<std::string>(s.policy_choices().begin(), s.policy_choices().begin() + 3),
            builtin);
  std::vector<std::string> labels(s.policy_labels().begin() + 3, s.policy_labels().end());
  std::sort(labels.begin(), labels.end());
  std::sort(want_labels.begin(), want_labels.end());
  EXPECT_EQ(labels, want_labels);
  s.AdoptEnv(s.PrepareEnv("MassPush1"));
  const std::string shipped =
      std::filesystem::weakly_canonical(AssetPath("policies/MassPush1-semdp-9M-seed0.bin"))
          .string();
  const std::vector<std::string>& choices = s.policy_choices();
  ASSERT_EQ(s.policy_labels().size(), choices.size());
  const auto at = std::find(choices.begin(), choices.end(), shipped);
  ASSERT_NE(at, choices.end());
  EXPECT_EQ(s.policy_labels()[at - choices.begin()], "MassPush1-semdp-9M-seed0.bin");
  EXPECT_EQ(std::vector<std::string>(choices.begin(), choices.begin() + 3), builtin);
}

// A trained policy picked in the session runs with the follower it was trained with (its
// recorded extra.follower, as eval uses it); a built-in policy keeps the follower in use; a
// follower the user chose (--follower, or an edit in the panel) stays, whatever is picked.
TEST(ViewerSession, APickedPolicyBringsItsRecordedFollowerUnlessTheUserChoseOne) {
  const std::string push = AssetPath("policies/CarPush2-semdp-push-9M-seed0.bin");
  const std::string plain = AssetPath("policies/CarPush2-semdp-9M-seed0.bin");
  // What each policy records, read from the files themselves.
  const auto recorded = [](const std::string& policy) {
    return learn::RecordedFollowerOf(learn::ReadCheckpointHeader(policy));
  };
  const std::string push_follower = std::filesystem::path(recorded(push).name).filename().string();
  const std::string plain_follower =
      std::filesystem::path(recorded(plain).name).filename().string();
  ASSERT_NE(push_follower, plain_follower);
  const auto learned = [](const std::string& file) { return "learned (" + file + ")"; };

  ViewerSession s(Config("CarPush2", 1000));
  EXPECT_EQ(s.loop().follower_path, "");
  const std::string analytic = s.runner()->follower_name();
  s.SwitchPolicy(push);
  Frame(&s);
  EXPECT_EQ(s.runner()->follower_name(), learned(push_follower));
  s.SwitchPolicy(plain);
  Frame(&s);
  EXPECT_EQ(s.runner()->follower_name(), learned(plain_follower));
  s.SwitchPolicy("scripted");
  EXPECT_EQ(s.runner()->follower_name(), learned(plain_follower));
  // The panel's "analytic" button: the user's choice, kept when a policy is picked.
  LoopSettings edited = s.loop();
  edited.follower_path = "";
  s.SetLoop(edited);
  EXPECT_EQ(s.runner()->follower_name(), analytic);
  s.SwitchPolicy(push);
  Frame(&s);
  EXPECT_EQ(s.runner()->follower_name(), analytic);

  // A baseline of another environment is refused, and the session keeps its policy.
  try {
    s.SwitchPolicy(kBaseline());
    ADD_FAILURE() << "a PointPush1 baseline was taken on CarPush2";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("was trained on PointPush1, not CarPush2"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(s.policy_name(), std::filesystem::weakly_canonical(push).string());
  EXPECT_NE(s.runner(), nullptr);

  SessionConfig pinned = Config("CarPush2", 1000);
  pinned.loop.follower_path = recorded(plain).found;
  pinned.follower_pinned = true;
  ViewerSession p(pinned);
  p.SwitchPolicy(push);
  Frame(&p);
  EXPECT_EQ(p.runner()->follower_name(), learned(plain_follower));
}

// A running episode that ends early (an Ant flip) pauses on its last step under the default
// rule, at the step where the plain loop with the same seed, policy and follower ends; Space
// then starts the next seed. Scrubbed back and run again, it pauses at the end again; scrubbed
// to the end, one Space goes on. "next" never pauses, and "pause" stops at the time limit too.
TEST(ViewerSession, ARunPausesAtAnEarlyEndAndGoesOnToTheNextSeed) {
  const std::string policy = AssetPath("policies/AntPush1-semdp-push-flipnotterm-9M-seed0.bin");
  LoopSettings loop;
  loop.load_follower = learn::LoadLearnedFollower;
  loop.follower_path = learn::RecordedFollowerOf(learn::ReadCheckpointHeader(policy)).found;
  // The reference: the first seed whose episode the plain loop ends by a flip, and where.
  Env env(ParseEnvName("AntPush1"));
  uint64_t seed = 0;
  int flip_step = -1;
  for (; seed < 10; ++seed) {
    std::unique_ptr<EpisodeDriver> plain =
        learn::MakeEpisodeDriver(&env, policy, nullptr, seed, loop);
    plain->Reset(seed);
    while (!env.done()) plain->Step();
    if (EpisodeEndOf(plain->last_result()) == EpisodeEnd::kFlipped) {
      flip_step = env.step_count();
      break;
    }
  }
  ASSERT_GT(flip_step, 0) << "no flip in seeds 0-9: pick another early end";
  ASSERT_LT(flip_step, kEpisodeSteps);

  SessionConfig c = Config("AntPush1", seed);
  c.policy = policy;
  ASSERT_EQ(c.at_end, AtEpisodeEnd::kPauseIfEarly);  // the default
  ViewerSession s(c);
  s.Set("speed", "20");
  FramesUntil(
      &s, [&] { return s.paused(); }, 2000);
  ASSERT_TRUE(s.paused());
  EXPECT_EQ(s.env().step_count(), flip_step);
  EXPECT_EQ(s.seed(), seed);
  EXPECT_EQ(s.episode_end(), EpisodeEnd::kFlipped);
  EXPECT_EQ(s.FrameLog().Get("episode_end").AsString(), "flipped");
  for (int i = 0; i < 3; ++i) Frame(&s);  // it stays
  EXPECT_EQ(s.env().step_count(), flip_step);
  s.Key(ViewerKey::kPause);  // Space: go on
  Frame(&s);
  EXPECT_EQ(s.seed(), seed + 1);
  EXPECT_EQ(s.env().step_count(), 0);
  EXPECT_EQ(s.episode_end(), EpisodeEnd::kNotEnded);
  EXPECT_FALSE(s.FrameLog().Has("episode_end"));

  ViewerSession again(c);
  again.Set("speed", "20");
  FramesUntil(
      &again, [&] { return again.paused(); }, 2000);
  ASSERT_EQ(again.env().step_count(), flip_step);
  again.ScrubTo(flip_step - 15);
  EXPECT_EQ(again.episode_end(), EpisodeEnd::kNotEnded);
  again.Key(ViewerKey::kPause);
  FramesUntil(
      &again, [&] { return again.paused(); }, 200);
  EXPECT_EQ(again.env().step_count(), flip_step);
  EXPECT_EQ(again.seed(), seed);
  again.ScrubTo(1000000);  // the last recorded step: the end
  EXPECT_EQ(again.episode_end(), EpisodeEnd::kFlipped);
  again.Key(ViewerKey::kPause);
  Frame(&again);
  EXPECT_EQ(again.seed(), seed + 1);

  SessionConfig next = c;
  next.at_end = AtEpisodeEnd::kNextEpisode;
  ViewerSession n(next);
  n.Set("speed", "20");
  FramesUntil(
      &n, [&] { return n.seed() != seed || n.paused(); }, 2000);
  EXPECT_FALSE(n.paused());
  EXPECT_EQ(n.seed(), seed + 1);

  // The time limit: "pause" stops there, the default goes on.
  ViewerSession point(Config("PointPush1", 3));
  point.Set("at_end", "pause");
  EXPECT_EQ(point.at_end(), AtEpisodeEnd::kPause);
  point.Set("speed", "20");
  FramesUntil(
      &point, [&] { return point.paused(); }, 2000);
  EXPECT_EQ(point.env().step_count(), kEpisodeSteps);
  EXPECT_EQ(point.episode_end(), EpisodeEnd::kTimeLimit);
  point.Set("at_end", "pause-early");
  point.Key(ViewerKey::kPause);
  FramesUntil(
      &point, [&] { return point.seed() != 3 || point.paused(); }, 200);
  EXPECT_EQ(point.seed(), 4u);
  EXPECT_FALSE(point.paused());
  EXPECT_THROW(point.Set("at_end", "sometimes"), Error);
  EXPECT_EQ(point.at_end(), AtEpisodeEnd::kPauseIfEarly);
}

TEST(PersistedSettings, RoundTripsAndToleratesOldOrCorruptFiles) {
  const std::string dir = testing::FreshTempDir("settings");
  const char* old = std::getenv("XDG_CONFIG_HOME");
  const std::string saved = old ? old : "";
  ::setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  EXPECT_EQ(PersistedSettings::Path(), dir + "/semdp/viewer.json");
  PersistedSettings s;
  s.eps_m = 0.35;
  s.solver = "ipopt";
  s.left_column = false;
  s.right_width_px = 410;
  s.window_w = 1920;
  s.window_h = 1080;
  s.at_end = "pause";
  s.Save();
  PersistedSettings back = PersistedSettings::Load();
  EXPECT_EQ(back.eps_m, 0.35);
  EXPECT_EQ(back.solver, "ipopt");
  EXPECT_FALSE(back.left_column);
  EXPECT_TRUE(back.right_column);
  EXPECT_EQ(back.right_width_px, 410);
  EXPECT_EQ(back.window_w, 1920);
  EXPECT_EQ(back.at_end, "pause");
  // A file of an older viewer (no column keys), with an absurd window and an unknown rule at
  // an episode's end: defaults for those.
  WriteFileAtomic(PersistedSettings::Path(),
                  R"({"eps": 0.6, "window_w": 1e9, "window_h": 700, "right_width_px": -5,
                      "at_end": "sometimes"})");
  back = PersistedSettings::Load();
  EXPECT_EQ(back.eps_m, 0.6);
  EXPECT_EQ(back.window_w, 1280);
  EXPECT_EQ(back.window_h, 720);
  EXPECT_TRUE(back.left_column);
  EXPECT_EQ(back.right_width_px, 0);
  EXPECT_EQ(back.at_end, "pause-early");
  WriteFileAtomic(PersistedSettings::Path(), "{not json");
  back = PersistedSettings::Load();  // a warning, and the defaults
  EXPECT_EQ(back.eps_m, PersistedSettings().eps_m);
  std::filesystem::remove_all(dir);
  if (old)
    ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
  else
    ::unsetenv("XDG_CONFIG_HOME");
}

}  // namespace
}  // namespace semdp::ui
