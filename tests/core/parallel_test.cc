// ParallelFor (core/parallel.h): every index once, the stop rule, and errors that do not
// depend on the thread count.
#include "core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace supportbench {
namespace {

TEST(ParallelFor, RunsEveryIndexOnceForAnyThreadCount) {
  for (int threads : {0, 1, 2, 3, 8, 64}) {
    std::vector<std::atomic<int>> runs(100);
    ParallelForEach(5, 100, threads, [&](std::size_t i) { ++runs[i]; });
    for (std::size_t i = 0; i < runs.size(); ++i) {
      EXPECT_EQ(runs[i].load(), i < 5 ? 0 : 1) << "index " << i << ", threads " << threads;
    }
  }
}

TEST(ParallelFor, OneThreadRunsInOrderOnTheCaller) {
  std::vector<std::size_t> order;
  const std::thread::id caller = std::this_thread::get_id();
  bool on_caller = true;
  ParallelForEach(0, 10, 1, [&](std::size_t i) {
    order.push_back(i);
    on_caller = on_caller && std::this_thread::get_id() == caller;
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_TRUE(on_caller);
}

TEST(ParallelFor, EmptyRangesRunNothing) {
  int calls = 0;
  ParallelForEach(3, 3, 2, [&](std::size_t) { ++calls; });
  ParallelForEach(4, 2, 2, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_THROW(ParallelForEach(0, 1, -1, [](std::size_t) {}), std::invalid_argument);
}

// No index above the first stop is started; every index below it runs.
TEST(ParallelFor, StopsAfterTheSmallestFalse) {
  for (int threads : {1, 2, 4}) {
    std::vector<std::atomic<int>> runs(200);
    ParallelFor(0, 200, threads, [&](std::size_t i) {
      ++runs[i];
      return i != 37 && i != 120;
    });
    for (std::size_t i = 0; i <= 37; ++i) EXPECT_EQ(runs[i].load(), 1) << i;
    // Indices claimed before the stop was seen may run, each once; with one thread, none.
    int started_above = 0;
    for (std::size_t i = 38; i < 200; ++i) {
      EXPECT_LE(runs[i].load(), 1) << i;
      started_above += runs[i].load();
    }
    if (threads == 1) {
      EXPECT_EQ(started_above, 0);
    }
  }
}

// The exception of the smallest throwing index, whatever the threads and however slow it is.
TEST(ParallelFor, RethrowsTheSmallestIndexsError) {
  for (int threads : {1, 2, 4}) {
    try {
      ParallelForEach(0, 64, threads, [](std::size_t i) {
        if (i == 9) {
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
          throw std::runtime_error("index 9");
        }
        if (i == 10 || i == 50) throw std::runtime_error("index " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception, threads " << threads;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "index 9") << "threads " << threads;
    }
  }
}

}  // namespace
}  // namespace supportbench
