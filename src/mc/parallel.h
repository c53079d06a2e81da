// Deterministic parallel reduction over fixed chunks.
//
// The work [0, n) is cut into chunks of a fixed size that does not depend on the number of
// threads; chunk c draws its randomness from RandomStream(seed, c) (or any address derived
// from c), produces a partial result, and the partials are merged serially in chunk order.
// The result is therefore bit-identical for 1, 2 or 64 threads.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace ruleta::mc {

// What every estimator takes besides its integrand: the seed, the thread count (0 = all
// hardware threads) and the chunk size (samples per addressed stream).
struct RunOptions {
  std::uint64_t seed = 1;
  int threads = 0;
  std::uint64_t chunk = 1u << 14;
};

// Points generated ahead of evaluation in the estimators' inner loops (see crude.h).
inline constexpr std::uint64_t kPointBlock = 64;

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

namespace detail {

// One task arena per requested thread count, created on first use and kept: creating an arena
// costs tens of microseconds, which showed up on runs of a few hundred microseconds.
inline tbb::task_arena& arena_for(int threads) {
  // Never destroyed: no ordering problem with TBB's own teardown at exit.
  static std::mutex* mutex = new std::mutex;
  static auto* arenas = new std::map<int, std::unique_ptr<tbb::task_arena>>;
  const std::lock_guard<std::mutex> lock(*mutex);
  std::unique_ptr<tbb::task_arena>& a = (*arenas)[threads];
  if (!a) a = std::make_unique<tbb::task_arena>(threads);
  return *a;
}

}  // namespace detail

// Runs `fn(index)` for index in [0, count) on `threads` threads (0 = all). Called from inside
// a parallel region of the same width (nested loops), it joins that region's arena.
template <class Fn>
void parallel_for_index(std::uint64_t count, int threads, Fn&& fn) {
  if (count == 0) return;
  if (threads == 1 || count == 1) {
    for (std::uint64_t i = 0; i < count; ++i) fn(i);
    return;
  }
  auto loop = [&] {
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, count, 1),
                      [&](const tbb::blocked_range<std::uint64_t>& r) {
                        for (std::uint64_t i = r.begin(); i != r.end(); ++i) fn(i);
                      });
  };
  if (threads <= 0 || tbb::this_task_arena::max_concurrency() == threads)
    loop();  // the current arena: the default one has all hardware threads
  else
    detail::arena_for(threads).execute(loop);
}

// Reduces chunk partials: body(chunk_index, begin, end, Partial& out) fills one partial per
// chunk; partials are merged with Partial::merge in chunk order.
template <class Partial, class Body>
Partial reduce_chunks(std::uint64_t n, std::uint64_t chunk, int threads, Body&& body) {
  chunk = std::max<std::uint64_t>(chunk, 1);
  const std::uint64_t chunks = (n + chunk - 1) / chunk;
  std::vector<Partial> partials(chunks);
  parallel_for_index(chunks, threads, [&](std::uint64_t c) {
    const std::uint64_t begin = c * chunk;
    const std::uint64_t end = std::min(n, begin + chunk);
    body(c, begin, end, partials[c]);
  });
  Partial total{};
  for (const Partial& p : partials) total.merge(p);
  return total;
}

}  // namespace ruleta::mc
