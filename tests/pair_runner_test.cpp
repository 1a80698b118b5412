// PairRunner: both pieces run (at once when parallel: each waits for the other to start),
// every call returns after both finished, and an exception from either reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "engine/core/pair_runner.h"

namespace semdp {
namespace {

TEST(PairRunner, RunsBothAndReturnsWhenBothAreDone) {
  for (bool parallel : {false, true}) {
    PairRunner pair(parallel);
    EXPECT_EQ(pair.parallel(), parallel);
    long long a = 0, b = 0;
    for (int i = 0; i < 2000; ++i) pair.Run([&] { a += i; }, [&] { b += 2 * i; });
    EXPECT_EQ(a, 1999LL * 2000 / 2);
    EXPECT_EQ(b, 1999LL * 2000);
  }
}

TEST(PairRunner, ParallelPiecesOverlapAndSequentialOnesRunInOrder) {
  // Each piece waits (bounded) for the other to have started: only possible when both run at
  // once.
  PairRunner pair(true);
  std::atomic<int> started{0};
  bool met_first = false, met_second = false;
  auto meet = [&](bool* met) {
    ++started;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (started.load() < 2 && std::chrono::steady_clock::now() < until)
      std::this_thread::yield();
    *met = started.load() == 2;
  };
  pair.Run([&] { meet(&met_first); }, [&] { meet(&met_second); });
  EXPECT_TRUE(met_first);
  EXPECT_TRUE(met_second);
  std::vector<int> order;
  PairRunner(false).Run([&] { order.push_back(1); }, [&] { order.push_back(2); });
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
}

TEST(PairRunner, AnExceptionFromEitherPieceReachesTheCaller) {
  for (bool parallel : {false, true}) {
    PairRunner pair(parallel);
    bool other_ran = false;
    EXPECT_THROW(pair.Run([&] { other_ran = true; }, [] { throw std::runtime_error("second"); }),
                 std::runtime_error);
    EXPECT_TRUE(other_ran);
    try {
      pair.Run([] { throw std::logic_error("first"); }, [] { throw std::runtime_error("second"); });
      ADD_FAILURE() << "nothing thrown";
    } catch (const std::logic_error& e) {
      EXPECT_STREQ(e.what(), "first");  // the first's, when both throw
    }
    int n = 0;
    pair.Run([&] { ++n; }, [&] { ++n; });  // still usable
    EXPECT_EQ(n, 2);
  }
}

}  // namespace
}  // namespace semdp
