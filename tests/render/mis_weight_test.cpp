// mis_weight_over_pdf(h, pf, pg) = w(pf, pg)/pf, the NEE weight the path integrator applies with
// one division: against mis_weight/pf for the balance and power heuristics (β = 2 by the short
// form, β = 3 by the general one) over densities from 1e-30 to 1e30 (beyond, the reference's w
// underflows where w/pf does not), with pg = 0 and ∞ included.
#include <gtest/gtest.h>

#include <cmath>

#include "mc/rng.h"
#include "render/integrators/mis_weight.h"

namespace ruleta::render {
namespace {

TEST(MisWeightOverPdf, EqualsTheWeightOverTheDensity) {
  mc::RandomStream rng(17, 0);
  for (const mc::mis::Heuristic h :
       {mc::mis::balance(), mc::mis::power(2.0), mc::mis::power(3.0)}) {
    for (int i = 0; i < 20000; ++i) {
      const double pf = std::pow(10.0, 60.0 * rng.uniform() - 30.0);
      const double pg = i % 97 == 0   ? INFINITY
                        : i % 89 == 0 ? 0.0
                                      : std::pow(10.0, 60.0 * rng.uniform() - 30.0);
      const double expected = mis_weight(h, pf, pg) / pf, got = mis_weight_over_pdf(h, pf, pg);
      ASSERT_TRUE(std::isfinite(got)) << pf << " " << pg;
      ASSERT_NEAR(got, expected, 1e-14 * expected) << pf << " " << pg;
    }
  }
}

}  // namespace
}  // namespace ruleta::render
