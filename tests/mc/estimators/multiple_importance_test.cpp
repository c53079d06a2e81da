// Combined estimators: unbiased for every heuristic, measured variance equal to the variance
// computed by quadrature, and Veach's bound for the balance heuristic (Veach 1997, thm 9.2):
//   Var F_bal ≤ Var F_w + (1/min n_i − 1/Σ n_i) I²   for any other weighting w.
#include "mc/estimators/multiple_importance.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>

#include "mc/estimators/closed_forms.h"
#include "mc/technique.h"

namespace ruleta::mc {
namespace {
using namespace test;
using Fn = std::function<double(double)>;
using Tech = InverseCdfTechnique<Fn, Fn>;

// f(x) = e^{3x} on [0,1], I = (e³ − 1)/3, and three techniques positive on all of [0,1].
double f1(double x) { return std::exp(3.0 * x); }
const double kI = (std::exp(3.0) - 1.0) / 3.0;
std::vector<Tech> techniques() {
  const double c = 1.0 - std::exp(-1.0);
  return {
      Tech(Fn([](double x) { return (x >= 0 && x <= 1) ? 0.5 + x : 0.0; }),  // (1 + 2x)/2
           Fn([](double u) { return 0.5 * (std::sqrt(1.0 + 8.0 * u) - 1.0); })),
      Tech(Fn([](double x) { return (x >= 0 && x <= 1) ? 1.0 : 0.0; }),
           Fn([](double u) { return u; })),
      Tech(Fn([c](double x) { return (x >= 0 && x <= 1) ? std::exp(-x) / c : 0.0; }),
           Fn([c](double u) { return -std::log(1.0 - u * c); })),
  };
}
const std::array<std::uint64_t, 3> kCounts = {60000, 30000, 90000};

// Midpoint quadrature on [0,1] with 2·10⁵ cells (error ~1e-6 relative even for the
// discontinuous max/cutoff weights, far below the statistical errors tested against).
double quadrature(const std::function<double(double)>& g) {
  const int m = 200000;
  double s = 0.0;
  for (int j = 0; j < m; ++j) s += g((j + 0.5) / m);
  return s / m;
}

struct TheoreticalVariance {
  double of_estimate;  // Var F = Σ_i Var_i[w_i f/p_i]/n_i
  double of_variance;  // Var of the estimated Var F: Σ_i (μ4_i − σ_i⁴)/n_i / n_i²
};

TheoreticalVariance theory(const mis::Heuristic& h, const std::vector<Tech>& t) {
  const std::size_t k = t.size();
  double total = 0.0;
  for (auto n : kCounts) total += double(n);
  TheoreticalVariance out{0.0, 0.0};
  for (std::size_t i = 0; i < k; ++i) {
    std::array<double, 5> m{};
    for (int p = 1; p <= 4; ++p)
      m[p] = quadrature([&](double x) {
        std::array<double, 3> q, share;
        const double xs[] = {x};
        for (std::size_t j = 0; j < k; ++j) {
          q[j] = double(kCounts[j]) * t[j].pdf(xs);
          share[j] = double(kCounts[j]) / total;
        }
        const double w = h.weight(i, q, share);
        const double pi = t[i].pdf(xs);
        return w == 0.0 ? 0.0 : std::pow(w * f1(x) / pi, p) * pi;
      });
    const double var = central_variance(m[1], m[2]);
    const double n = double(kCounts[i]);
    out.of_estimate += var / n;
    out.of_variance += (central_fourth(m[1], m[2], m[3], m[4]) - var * var) / n / (n * n);
  }
  return out;
}

std::vector<mis::Heuristic> all_heuristics() {
  return {mis::average(),  mis::maximum(),  mis::balance(),
          mis::power(2.0), mis::power(3.5), mis::cutoff(0.6)};
}

TEST(MultiSampleMis, UnbiasedAndVarianceMatchesQuadratureForEveryHeuristic) {
  const auto t = techniques();
  const auto f = [](std::span<const double> x) { return f1(x[0]); };
  for (const auto& h : all_heuristics()) {
    RunOptions opt;
    opt.seed = 77;
    const Estimate e = mis_multi_sample(f, std::span<const Tech>(t), kCounts, h, opt);
    // 5σ z-tests (false alarm 5.7e-7 each).
    EXPECT_LT(std::abs(z_score(e, kI)), kFiveSigma) << mis::name(h.kind);
    const TheoreticalVariance v = theory(h, t);
    const double z = (e.variance_of_mean() - v.of_estimate) / std::sqrt(v.of_variance);
    EXPECT_LT(std::abs(z), kFiveSigma)
        << mis::name(h.kind) << " measured " << e.variance_of_mean() << " theory " << v.of_estimate;
    EXPECT_EQ(e.samples, 180000u);
  }
}

TEST(MultiSampleMis, BalanceHeuristicWithinVeachBound) {
  const auto t = techniques();
  double total = 0.0, smallest = 1e300;
  for (auto n : kCounts) total += double(n), smallest = std::min(smallest, double(n));
  const double slack = (1.0 / smallest - 1.0 / total) * kI * kI;
  const double balance = theory(mis::balance(), t).of_estimate;
  for (const auto& h : all_heuristics()) {
    const double other = theory(h, t).of_estimate;
    EXPECT_LE(balance, other + slack) << mis::name(h.kind);
  }
  // Balance is also never worse than the power heuristic by more than the bound on the
  // *measured* variances (the margin is many standard errors wide: see the test above).
  const auto f = [](std::span<const double> x) { return f1(x[0]); };
  const auto bal = mis_multi_sample(f, std::span<const Tech>(t), kCounts, mis::balance());
  const auto avg = mis_multi_sample(f, std::span<const Tech>(t), kCounts, mis::average());
  EXPECT_LE(bal.variance_of_mean(), avg.variance_of_mean() + slack);
  // The average heuristic is the plain mixture: here clearly worse than balance.
  EXPECT_LT(bal.variance_of_mean(), avg.variance_of_mean());
}

TEST(OneSampleMis, BalanceSamplesTheMixtureDensity) {
  const auto t = techniques();
  const std::array<double, 3> c = {0.5, 0.2, 0.3};
  const auto f = [](std::span<const double> x) { return f1(x[0]); };
  const std::uint64_t n = 300000;
  for (const auto& h : {mis::balance(), mis::power(), mis::maximum()}) {
    const Estimate e = mis_one_sample(f, std::span<const Tech>(t), c, h, n);
    EXPECT_LT(std::abs(z_score(e, kI)), kFiveSigma) << mis::name(h.kind);
  }
  // Balance: F₁ = f / Σ c_k p_k, Var = ∫ f²/Σc p − I² (closed form by quadrature).
  auto mixture = [&](double x) {
    const double xs[] = {x};
    return c[0] * t[0].pdf(xs) + c[1] * t[1].pdf(xs) + c[2] * t[2].pdf(xs);
  };
  std::array<double, 5> m{};
  for (int p = 1; p <= 4; ++p)
    m[p] = quadrature([&](double x) { return std::pow(f1(x) / mixture(x), p) * mixture(x); });
  const double sigma2 = central_variance(m[1], m[2]);
  const Estimate e = mis_one_sample(f, std::span<const Tech>(t), c, mis::balance(), n);
  const double s2 = e.variance_of_mean() * double(n);
  EXPECT_LT(
      std::abs(variance_z_score(s2, sigma2, central_fourth(m[1], m[2], m[3], m[4]), double(n))),
      kFiveSigma);
}

TEST(MultiSampleMis, BadArguments) {
  const auto t = techniques();
  const auto f = [](std::span<const double> x) { return f1(x[0]); };
  const std::array<std::uint64_t, 2> two = {10, 10};
  EXPECT_THROW(mis_multi_sample(f, std::span<const Tech>(t), two, mis::balance()),
               std::invalid_argument);
  const std::array<double, 3> bad = {0.5, 0.5, 0.5};
  EXPECT_THROW(mis_one_sample(f, std::span<const Tech>(t), bad, mis::balance(), 100),
               std::invalid_argument);
}

}  // namespace
}  // namespace ruleta::mc
