// RandomStream::fill_u32 (16 interleaved LCG lanes, rng.cpp) against next_u32 one at a time.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "mc/rng.h"

namespace ruleta::mc {
namespace {

// Every block size around the lane count and its multiples, from several streams and
// starting points: the same numbers, and afterwards the same stream state.
TEST(RandomStream, FillMatchesOneAtATime) {
  for (std::uint64_t address : {0ull, 1ull, 977ull})
    for (std::size_t n :
         {0u, 1u, 7u, 8u, 9u, 15u, 16u, 17u, 23u, 24u, 31u, 32u, 40u, 64u, 255u, 256u, 1001u}) {
      RandomStream a(31, address), b(31, address);
      for (int skip = 0; skip < static_cast<int>(address % 5); ++skip)
        (void)a.next_u32(), (void)b.next_u32();
      std::vector<std::uint32_t> got(n), want(n);
      a.fill_u32(got);
      for (auto& w : want) w = b.next_u32();
      ASSERT_EQ(got, want) << "n " << n << " address " << address;
      for (int k = 0; k < 20; ++k) ASSERT_EQ(a.next_u32(), b.next_u32()) << "state after n " << n;
    }
}

// Blocks and single draws interleaved stay in step with a stream drawn one at a time.
TEST(RandomStream, FillInterleavesWithSingleDraws) {
  RandomStream a(5, 6), b(5, 6);
  std::vector<std::uint32_t> block(37);
  for (int round = 0; round < 50; ++round) {
    a.fill_u32(block);
    for (std::uint32_t v : block) ASSERT_EQ(v, b.next_u32());
    ASSERT_EQ(a.uniform(), b.uniform());
  }
}

}  // namespace
}  // namespace ruleta::mc
