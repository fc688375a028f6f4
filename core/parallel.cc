// ParallelFor: an atomic counter hands out indices in order; the smallest stopping index is
// kept in another atomic, so no thread starts an index above it.
#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

namespace supportbench {

void ParallelFor(std::size_t begin, std::size_t end, int threads,
                 const std::function<bool(std::size_t)>& body) {
  if (threads < 0) throw std::invalid_argument("ParallelFor: threads must be >= 0");
  if (end <= begin) return;
  const std::size_t n = end - begin;
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::min(n, threads > 0 ? static_cast<std::size_t>(threads) : cores);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> stop_at{n};  // the smallest index that stopped the loop
  const auto stop = [&](std::size_t k) {
    std::size_t seen = stop_at.load();
    while (k < seen && !stop_at.compare_exchange_weak(seen, k)) {
    }
  };
  const auto work = [&] {
    for (std::size_t k = next++; k < n && k < stop_at.load(); k = next++) {
      try {
        if (!body(begin + k)) stop(k);
      } catch (...) {
        errors[k] = std::current_exception();
        stop(k);
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t t = 1; t < workers; ++t) {
    try {
      pool.emplace_back(work);
    } catch (...) {
      break;  // no more threads to be had: the others do the rest
    }
  }
  work();
  for (std::thread& t : pool) t.join();
  // Indices below stop_at ran and returned true; calls above it may or may not have started
  // (scheduling), so only the stopping index's own exception is the caller's.
  const std::size_t k = stop_at.load();
  if (k < n && errors[k]) std::rethrow_exception(errors[k]);
}

void ParallelForEach(std::size_t begin, std::size_t end, int threads,
                     const std::function<void(std::size_t)>& body) {
  ParallelFor(begin, end, threads, [&body](std::size_t i) {
    body(i);
    return true;
  });
}

}  // namespace supportbench
