// The worker pool: every index exactly once for any thread count, really on several threads,
// and an exception from an item rethrown on the caller's thread after the others stopped.
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/worker_pool.hpp"

namespace ctrlbench {
namespace {

TEST(WorkerPool, CallsEveryIndexOfTheRangeExactlyOnce) {
  for (unsigned threads : {0u, 1u, 2u, 3u, 8u}) {
    for (std::size_t n : {0u, 1u, 2u, 7u, 100u}) {
      std::vector<std::atomic<int>> calls(n + 5);
      for_each_index(5, 5 + n, threads, [&](std::size_t i) { ++calls[i]; });
      for (std::size_t i = 0; i < calls.size(); ++i) {
        EXPECT_EQ(calls[i].load(), i < 5 ? 0 : 1) << threads << " threads, index " << i;
      }
    }
  }
}

TEST(WorkerPool, RunsItemsOnAsManyThreadsAsAsked) {
  // Each of the first two items waits until the other has started: only two threads finish.
  std::atomic<int> inside{0};
  std::set<std::thread::id> ids;
  std::mutex m;
  for_each_index(0, 2, 2, [&](std::size_t) {
    ++inside;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (inside.load() < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    const std::lock_guard lock(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(inside.load(), 2);
  EXPECT_EQ(ids.size(), 2u);
  EXPECT_TRUE(ids.count(std::this_thread::get_id()));  // the caller is one of them
}

TEST(WorkerPool, RethrowsTheFirstExceptionAndStopsHandingOutItems) {
  std::atomic<std::size_t> calls{0};
  try {
    for_each_index(0, 1000, 2, [&](std::size_t i) {
      ++calls;
      if (i == 3) throw std::runtime_error("item 3");
      if (i > 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 3");
  }
  // Items 0..3, and what the other thread took (1 ms each) before it saw the stop: not 1000.
  EXPECT_LT(calls.load(), 100u);
}

}  // namespace
}  // namespace ctrlbench
