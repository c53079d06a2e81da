// bench/genz_batched.h against bench/genz.h: the batched Genz integrands the benchmarks time
// are the point-form functions (values within libmvec's rounding), on random points and on the
// discontinuous family's edges, in blocks of every length (vector bodies and scalar tails).
#include "../bench/genz_batched.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mc/integrand.h"

namespace ruleta::bench {
namespace {

template <TestFamily Family>
void expect_same_function(std::size_t d) {
  const TestFunction f(Family, d);
  const GenzIntegrand<Family> point(f);
  const GenzBatch<Family> batch(f);
  mc::RandomStream rng(3, d);
  for (std::size_t n : {1u, 3u, 8u, 63u, 64u, 65u, 200u}) {
    std::vector<double> xs(n * d), values(n, -1.0);
    for (double& x : xs) x = rng.uniform();
    if (Family == TestFamily::discontinuous) {  // points on the edges x₁ = u₁, x₂ = u₂: inside
      xs[0] = f.u()[0];
      if (d > 1 && n > 1) xs[d + 1] = f.u()[1];
    }
    batch(std::span<const double>(xs), std::span<double>(values));
    for (std::size_t i = 0; i < n; ++i) {
      const double want = point(std::span<const double>(xs.data() + i * d, d));
      // The arguments are formed in the same order, but the AVX2/AVX-512 clones may contract
      // a·x + s into one FMA (g++'s default -ffp-contract=fast) where the point form rounds
      // twice: up to d ulps of an argument of size ≤ 20, i.e. ≲ 1e-13 absolute (cos near its
      // zeros) or relative (exp); libmvec adds ≤ 4 ulp. A wrong formula or mask is O(1).
      EXPECT_NEAR(values[i], want, 1e-13 * std::abs(want) + 1e-13)
          << f.name() << " d=" << d << " n=" << n << " point " << i;
    }
  }
}

TEST(GenzBatch, SameFunctionAsThePointForm) {
  for (std::size_t d : {1u, 2u, 4u, 8u, 16u}) {
    expect_same_function<TestFamily::oscillatory>(d);
    expect_same_function<TestFamily::product_peak>(d);
    expect_same_function<TestFamily::corner_peak>(d);
    expect_same_function<TestFamily::gaussian>(d);
    expect_same_function<TestFamily::continuous>(d);
    expect_same_function<TestFamily::discontinuous>(d);
  }
}

// The batched form is a BatchedIntegrand (not a point integrand), so the estimators take it.
static_assert(mc::BatchedIntegrand<GenzBatch<TestFamily::oscillatory>>);

}  // namespace
}  // namespace ruleta::bench
