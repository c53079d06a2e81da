// PixelSampler: the random numbers of one camera sample, addressed by (seed, pixel, sample
// index) — sample i of pixel p always sees the same numbers whatever the thread count, tile
// order or pass structure, and one path can be replayed alone (--pixel, --sample).
#pragma once

#include <cstdint>

#include "mc/rng.h"
#include "render/geometry.h"

namespace ruleta::render {

class PixelSampler {
 public:
  PixelSampler(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample)
      : rng_(keys(seed, pixel, sample)) {}
  double get1d() { return rng_.uniform(); }
  Vec2 get2d() {
    const double a = rng_.uniform();
    return {a, rng_.uniform()};
  }

 private:
  // Two mixer rounds deep (mix64(seed) is the same for the whole render and can be hoisted), where
  // RandomStream(hash_combine(seed, pixel), sample) is five: the first numbers feed the filter,
  // the camera ray and the first query, so this chain is on every path's critical path. The
  // pixel key p is a full hash of (seed, pixel); the Weyl step s = sample·φ·2⁶⁴ is distinct
  // for distinct samples (odd multiplier); mix64 is a bijection, so distinct p + s give
  // distinct states, and the stream selector hashes a different combination of the same two.
  static mc::RandomStream::Keys keys(std::uint64_t seed, std::uint64_t pixel,
                                     std::uint64_t sample) {
    const std::uint64_t p = mc::mix64(pixel ^ mc::mix64(seed + 0x632be59bd9b4e019ULL));
    const std::uint64_t s = sample * 0x9e3779b97f4a7c15ULL;
    return {mc::mix64(p + s), mc::mix64(p ^ (s + 0xd1b54a32d192ed03ULL))};
  }
  mc::RandomStream rng_;
};

}  // namespace ruleta::render
