// Running many random walks: one primary estimate per walk, averaged.
//
// Walk w of point k draws its random numbers from RandomStream(hash_combine(seed, k), w)
// alone, so each walk is the same whatever the thread count or chunking; walks are grouped in
// chunks of RunOptions::chunk whose accumulators merge in chunk order (parallel.h), so the
// result is bit-identical for any thread count.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "mc/accumulator.h"
#include "mc/estimate.h"
#include "mc/parallel.h"
#include "mc/pareto_tail.h"
#include "mc/rng.h"

namespace ruleta::mc::integral_equation {

// One primary estimate and the number of transitions (kernel evaluations) the walk made.
struct WalkScore {
  double value = 0.0;
  std::uint64_t length = 0;
};

// The secondary estimate of N walks: value ± standard error, samples = N, evaluations = total
// transitions, plus the mean and the longest walk length, and the Pareto tail shape k̂ of the
// walks' scores (mc/pareto_tail.h): at k̂ ≥ 0.7 their variance does not exist for practical
// purposes and the error bar is not to be trusted (a source with a singularity, a kernel whose
// weights grow along long walks).
struct WalkEstimate {
  Estimate estimate;
  double mean_length = 0.0;
  std::uint64_t longest = 0;
  double tail_shape = std::numeric_limits<double>::quiet_NaN();
};

namespace detail {
struct WalkPartial {
  Accumulator scores;
  std::uint64_t steps = 0, longest = 0;
  void merge(const WalkPartial& o) {
    scores.merge(o.scores);
    steps += o.steps;
    longest = std::max(longest, o.longest);
  }
};
}  // namespace detail

inline RandomStream walk_stream(std::uint64_t seed, std::uint64_t point, std::uint64_t walk) {
  return RandomStream(hash_combine(seed, point), walk);
}

// Runs `walks` walks: primary(RandomStream&) -> WalkScore. `point` addresses the stream family.
template <class Primary>
WalkEstimate run_walks(std::uint64_t walks, std::uint64_t point, const RunOptions& run,
                       const Primary& primary) {
  if (walks < 2) throw std::invalid_argument("random walks: need at least 2 walks for an error");
  Stopwatch clock;
  // The largest scores, merged under a lock as each chunk ends: the same multiset in any order,
  // and O(√N) memory however many chunks there are.
  const std::size_t tail_capacity = pareto_tail_count(walks) + 1;
  LargestMagnitudes largest(tail_capacity);
  std::mutex largest_mutex;
  const auto total = reduce_chunks<detail::WalkPartial>(
      walks, run.chunk, run.threads,
      [&](std::uint64_t, std::uint64_t begin, std::uint64_t end, detail::WalkPartial& out) {
        LargestMagnitudes chunk_largest(tail_capacity);
        for (std::uint64_t w = begin; w < end; ++w) {
          RandomStream rng = walk_stream(run.seed, point, w);
          const WalkScore s = primary(rng);
          out.scores.add(s.value);
          chunk_largest.add(s.value);
          out.steps += s.length;
          out.longest = std::max(out.longest, s.length);
        }
        const std::lock_guard<std::mutex> lock(largest_mutex);
        largest.merge(chunk_largest);
      });
  WalkEstimate e;
  e.estimate = total.scores.estimate(total.steps, clock.seconds());
  e.mean_length = static_cast<double>(total.steps) / static_cast<double>(walks);
  e.longest = total.longest;
  e.tail_shape = pareto_tail_shape(largest.sorted());
  return e;
}

}  // namespace ruleta::mc::integral_equation
