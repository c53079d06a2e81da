// PixelSampler's addressing: sample i of pixel p always draws the same numbers, and the streams
// of neighbouring samples, pixels and seeds are independent (the keys are two mixer rounds
// deep, not RandomStream's five; pixel_sampler.h).
#include "render/pixel_sampler.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <set>
#include <vector>

#include "mc/statistics.h"

namespace ruleta::render {
namespace {

TEST(PixelSampler, SameAddressSameNumbers) {
  PixelSampler a(7, 1234, 5), b(7, 1234, 5);
  for (int i = 0; i < 64; ++i) EXPECT_EQ(a.get1d(), b.get1d());
}

TEST(PixelSampler, DifferentAddressesDiffer) {
  std::set<double> first;
  for (std::uint64_t p = 0; p < 40; ++p)
    for (std::uint64_t i = 0; i < 25; ++i) first.insert(PixelSampler(1, p, i).get1d());
  EXPECT_GT(first.size(), 995u);  // 1000 draws of a 32-bit number: a collision is ~1e-4 likely
  EXPECT_NE(PixelSampler(1, 0, 0).get1d(), PixelSampler(2, 0, 0).get1d());
}

// The k-th number of sampler A against the k-th of its neighbour B, over n = 2¹⁷ addresses,
// binned on a 32 × 32 grid: under independence the statistic is χ² with 1023 degrees of
// freedom. Neighbours: the next sample, the next pixel, both, and the next seed; k = 0 (what
// the filter and the camera ray use) and k = 5 (a first bounce). Eight tests, each failing
// with probability 1.25e-7 when the streams are independent: 1e-6 in all.
TEST(PixelSampler, NeighbouringStreamsAreIndependent) {
  constexpr int kBins = 32, kPairs = 1 << 17;
  constexpr double kAlpha = 1e-6 / 8;
  struct Neighbour {
    const char* name;
    std::uint64_t dseed, dpixel, dsample;
  };
  const std::array<Neighbour, 4> neighbours{{{"next sample", 0, 0, 1},
                                             {"next pixel", 0, 1, 0},
                                             {"next pixel and sample", 0, 1, 1},
                                             {"next seed", 1, 0, 0}}};
  for (const Neighbour& nb : neighbours) {
    for (int k : {0, 5}) {
      std::vector<int> counts(kBins * kBins, 0);
      for (int j = 0; j < kPairs; ++j) {
        // Addresses walk a 512-pixel row block and 256 sample indices.
        const std::uint64_t pixel = 1000 + (j % 512), sample = j / 512, seed = 42;
        PixelSampler a(seed, pixel, sample),
            b(seed + nb.dseed, pixel + nb.dpixel, sample + nb.dsample);
        double x = 0, y = 0;
        for (int m = 0; m <= k; ++m) x = a.get1d(), y = b.get1d();
        ++counts[static_cast<int>(x * kBins) * kBins + static_cast<int>(y * kBins)];
      }
      const double expected = double(kPairs) / (kBins * kBins);
      double chi2 = 0.0;
      for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
      const double p = mc::chi_square_survival(chi2, kBins * kBins - 1);
      EXPECT_GT(p, kAlpha) << nb.name << ", number " << k << ": chi2 = " << chi2;
    }
  }
}

}  // namespace
}  // namespace ruleta::render
