#include "mc/adaptive/lattice_samples.h"

#include <gtest/gtest.h>

#include <vector>

namespace ruleta::mc::vegas_detail {
namespace {

// The estimate of lattice_samples.h on hand-made records. New cube 0 holds two samples of
// weight 1 (values 1, 3) and four of weight ½ from a denser old cube (value 10): the weighted
// mean is (1 + 3 + ½·40)/(2 + 2) = 6, the weighted second moment (1 + 9 + ½·400)/4 = 52.5, so
// s² = 6/5 · (52.5 − 36) = 19.8 with 5 degrees of freedom, shrunk toward the centre rule's
// variance 2 by κ = 16: m2 = 5·19.8 + 16·2 = 131, dof = 21. New cube 1 has one sample (slot 0)
// and keeps the centre variance 7 at κ degrees of freedom. Slot 1 reads the other index.
TEST(LatticeSamples, WeightedVarianceShrunkTowardTheCentreRule) {
  std::vector<std::vector<LatticeSample>> chunks(2);
  chunks[0] = {{{0, 1}, 1.0, 1.0}, {{0, 1}, 3.0, 1.0}, {{1, 1}, 5.0, 1.0}};
  chunks[1] = {{{0, 0}, 10.0, 0.5}, {{0, 0}, 10.0, 0.5}, {{0, 0}, 10.0, 0.5}, {{0, 0}, 10.0, 0.5}};
  LatticeSampleScratch scratch;
  std::vector<double> m2{2.0 * 100.0, 7.0 * 40.0}, dof{100.0, 40.0};  // centre rule: s² 2 and 7
  statistics_from_samples(chunks, 0, m2, dof, scratch);
  EXPECT_NEAR(m2[0], 5.0 * 19.8 + 16.0 * 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(dof[0], 21.0);
  EXPECT_DOUBLE_EQ(m2[1], 16.0 * 7.0);
  EXPECT_DOUBLE_EQ(dof[1], 16.0);
  // Slot 1: cube 1 holds {1, 3, 5} at weight 1 (s² = 4, 2 dof), cube 0 the four 10s (s² = 0).
  std::vector<double> m2b{2.0 * 100.0, 7.0 * 40.0}, dofb{100.0, 40.0};
  statistics_from_samples(chunks, 1, m2b, dofb, scratch);
  EXPECT_NEAR(m2b[0], 16.0 * 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(dofb[0], 16.0 + 3.0);
  EXPECT_NEAR(m2b[1], 2.0 * 4.0 + 16.0 * 7.0, 1e-12);
  EXPECT_DOUBLE_EQ(dofb[1], 18.0);
}

}  // namespace
}  // namespace ruleta::mc::vegas_detail
