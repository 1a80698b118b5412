// The robot's trail: the same positions as a plain bounded queue, whatever the capacity, and
// copies that share full blocks but never see each other's later positions.
#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "engine/core/error.h"
#include "engine/loop/robot_trail.h"

namespace semdp {
namespace {

Vec2 PositionOf(int step) {
  return Vec2(0.5 * step, -1.0 * step);
}

void ExpectSame(const RobotTrail& trail, const std::deque<Vec2>& want, const char* what) {
  ASSERT_EQ(trail.size(), static_cast<int>(want.size())) << what;
  ASSERT_EQ(trail.empty(), want.empty()) << what;
  for (int i = 0; i < trail.size(); ++i) ASSERT_EQ(trail[i], want[static_cast<size_t>(i)]) << what;
  const std::vector<Vec2> iterated(trail.begin(), trail.end());
  ASSERT_EQ(iterated.size(), want.size()) << what;
  for (size_t i = 0; i < want.size(); ++i) ASSERT_EQ(iterated[i], want[i]) << what;
  if (!want.empty()) {
    EXPECT_EQ(trail.front(), want.front()) << what;
    EXPECT_EQ(trail.back(), want.back()) << what;
  }
}

TEST(RobotTrail, KeepsTheLastPositionsLikeABoundedQueueForAnyCapacity) {
  for (int capacity : {1, 2, 5, RobotTrail::kBlock - 1, RobotTrail::kBlock, RobotTrail::kBlock + 1,
                       3 * RobotTrail::kBlock, kPathHistorySteps}) {
    RobotTrail trail(capacity);
    std::deque<Vec2> want;
    ExpectSame(trail, want, "empty");
    for (int step = 0; step < 3 * kPathHistorySteps + 7; ++step) {
      trail.Push(PositionOf(step));
      want.push_back(PositionOf(step));
      if (static_cast<int>(want.size()) > capacity) want.pop_front();
      ExpectSame(trail, want, "after a push");
    }
    trail.Clear();
    ExpectSame(trail, {}, "cleared");
    trail.Push(PositionOf(9));
    ExpectSame(trail, {PositionOf(9)}, "a push after clearing");
  }
  EXPECT_THROW(RobotTrail(0), Error);
  RobotTrail two(2);
  two.Push(PositionOf(1));
  EXPECT_THROW(two[1], Error);
  EXPECT_THROW(two[-1], Error);
}

TEST(RobotTrail, ACopyIsItsOwnTrailAndSharesOnlyFullBlocks) {
  RobotTrail trail;  // the overlay's 400 positions
  std::deque<Vec2> want;
  std::vector<RobotTrail> copies;
  std::vector<std::deque<Vec2>> wanted;
  for (int step = 0; step < 1000; ++step) {
    trail.Push(PositionOf(step));
    want.push_back(PositionOf(step));
    if (static_cast<int>(want.size()) > kPathHistorySteps) want.pop_front();
    if (step % 97 == 0) {  // as the timeline keeps a snapshot
      copies.push_back(trail);
      wanted.push_back(want);
    }
  }
  for (size_t c = 0; c < copies.size(); ++c) ExpectSame(copies[c], wanted[c], "a kept copy");

  // A copy that goes on (the viewer scrubbed back and stepped again) changes neither the
  // trail it was copied from nor the other copies.
  RobotTrail branch = copies[5];
  std::deque<Vec2> branch_want = wanted[5];
  for (int step = 0; step < 100; ++step) {
    branch.Push(PositionOf(-step));
    branch_want.push_back(PositionOf(-step));
    if (static_cast<int>(branch_want.size()) > kPathHistorySteps) branch_want.pop_front();
  }
  ExpectSame(branch, branch_want, "the branch");
  ExpectSame(copies[5], wanted[5], "the copy it branched from");
  ExpectSame(trail, want, "the trail");

  // The oldest position lies in a full block, which the copy shares rather than holds: the
  // same object, not an equal one.
  const RobotTrail copy = trail;
  EXPECT_EQ(&copy.front(), &trail.front());
  // The newest positions are the copy's own.
  EXPECT_NE(&copy.back(), &trail.back());
  EXPECT_EQ(copy.back(), trail.back());
}

}  // namespace
}  // namespace semdp
