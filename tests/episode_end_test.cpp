// Why an episode ended, read from its last step, and the viewer's rule for what to do then.
#include <gtest/gtest.h>

#include <vector>

#include "engine/core/error.h"
#include "engine/env/env_spec.h"
#include "engine/env/episode_end.h"

namespace semdp {
namespace {

StepResult Ended(bool done, bool flipped, bool unplaceable, bool time_limit) {
  StepResult r;
  r.done = done;
  r.info.flipped = flipped;
  r.info.goal_unplaceable = unplaceable;
  r.info.time_limit = time_limit;
  return r;
}

TEST(EpisodeEnd, ReadsWhyFromTheLastStep) {
  EXPECT_EQ(EpisodeEndOf(StepResult{}), EpisodeEnd::kNotEnded);
  EXPECT_EQ(EpisodeEndOf(Ended(false, true, false, false)), EpisodeEnd::kNotEnded);
  EXPECT_EQ(EpisodeEndOf(Ended(true, false, false, true)), EpisodeEnd::kTimeLimit);
  EXPECT_EQ(EpisodeEndOf(Ended(true, true, false, false)), EpisodeEnd::kFlipped);
  EXPECT_EQ(EpisodeEndOf(Ended(true, true, false, true)), EpisodeEnd::kFlipped);  // both
  EXPECT_EQ(EpisodeEndOf(Ended(true, false, true, false)), EpisodeEnd::kGoalUnplaceable);
  EXPECT_EQ(EpisodeEndOf(Ended(true, false, false, false)), EpisodeEnd::kSingleGoalMet);
  EXPECT_FALSE(EndedEarly(EpisodeEnd::kNotEnded));
  EXPECT_FALSE(EndedEarly(EpisodeEnd::kTimeLimit));
  EXPECT_TRUE(EndedEarly(EpisodeEnd::kFlipped));
  EXPECT_TRUE(EndedEarly(EpisodeEnd::kGoalUnplaceable));
  EXPECT_TRUE(EndedEarly(EpisodeEnd::kSingleGoalMet));
  EXPECT_EQ(std::string(EpisodeEndName(EpisodeEnd::kNotEnded)), "");
  EXPECT_EQ(std::string(EpisodeEndName(EpisodeEnd::kFlipped)), "flipped");
  EXPECT_EQ(EpisodeEndText(EpisodeEnd::kFlipped), "the Ant fell (torso below 0.08 m)");
}

TEST(EpisodeEnd, ARealEpisodeEndsAtItsTimeLimit) {
  EnvOptions options;
  options.max_steps = 5;
  Env env(ParseEnvName("PointPush1"), options);
  env.reset(7);
  StepResult last;
  for (int t = 1; t <= 5; ++t) {
    last = env.step(std::vector<double>(static_cast<size_t>(env.action_dim()), 0.0));
    EXPECT_EQ(EpisodeEndOf(last), t < 5 ? EpisodeEnd::kNotEnded : EpisodeEnd::kTimeLimit) << t;
  }
}

TEST(AtEpisodeEnd, NamesParseBackAndTheRulePausesAsNamed) {
  for (AtEpisodeEnd a : kAtEpisodeEnds) EXPECT_EQ(ParseAtEpisodeEnd(AtEpisodeEndName(a)), a);
  try {
    ParseAtEpisodeEnd("Pause");
    FAIL() << "a wrong name was taken";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
  }
  // Rows: next, pause-early, pause. Columns: not ended, time limit, flipped.
  const bool want[3][3] = {{false, false, false}, {false, false, true}, {false, true, true}};
  const EpisodeEnd ends[3] = {EpisodeEnd::kNotEnded, EpisodeEnd::kTimeLimit, EpisodeEnd::kFlipped};
  for (int a = 0; a < 3; ++a)
    for (int e = 0; e < 3; ++e)
      EXPECT_EQ(PausesAt(kAtEpisodeEnds[a], ends[e]), want[a][e]) << a << " " << e;
}

}  // namespace
}  // namespace semdp
