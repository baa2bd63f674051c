#pragma once
/// @file
/// The one worker pool of ctrlbench (bench/runner.cpp's batches, tune/evaluator.cpp's
/// candidates): items handed out one at a time from a shared counter, so a long item does not
/// hold up a fixed slice of the others. Which thread runs which item varies; results that
/// depend only on their item's index are the same for every thread count.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ctrlbench {

/// Calls `body(i)` for every i in [first, last) on up to `threads` threads, the caller's one
/// of them (threads 0 or 1: all on the caller's). Returns when every call has returned. An
/// exception from `body` stops the handing out of items and is rethrown here (the first one),
/// after every thread has finished its item.
template <class Body>
void for_each_index(std::size_t first, std::size_t last, unsigned threads, Body&& body) {
  if (first >= last) return;
  std::atomic<std::size_t> next{first};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < last; i = next++) {
      try {
        body(i);
      } catch (...) {
        const std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = last;
      }
    }
  };
  const std::size_t helpers = std::min<std::size_t>(std::max(1u, threads), last - first) - 1;
  std::vector<std::thread> pool;
  pool.reserve(helpers);
  for (std::size_t t = 0; t < helpers; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace ctrlbench
