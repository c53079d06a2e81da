// Prints docs/estimators.md's table: for f(x) = eˣ on [0,1] (I = e − 1), each estimator's
// variance N·Var F_N three ways — the closed form (exact formula, evaluated by quadrature),
// the spread of R independent runs, and the mean of the error each run reported.
//   build/bench/estimator_variance_table [runs=400] [N=1000]
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "mc/estimators/control_variate.h"
#include "mc/estimators/crude.h"
#include "mc/estimators/importance.h"
#include "mc/estimators/latin_hypercube.h"
#include "mc/estimators/multiple_importance.h"
#include "mc/estimators/quasi_monte_carlo.h"
#include "mc/estimators/russian_roulette.h"
#include "mc/estimators/stratified.h"
#include "mc/technique.h"

using namespace ruleta::mc;
using Fn = std::function<double(double)>;
using Tech = InverseCdfTechnique<Fn, Fn>;

namespace {
const double kI = std::exp(1.0) - 1.0;
double f1(double x) { return std::exp(x); }

double quad(const std::function<double(double)>& g, double a = 0, double b = 1) {
  const int m = 1 << 18;
  double s = 0;
  for (int i = 0; i < m; ++i) s += g(a + (b - a) * (i + 0.5) / m);
  return s * (b - a) / m;
}

struct Row {
  std::string name, formula;
  double closed;  // N·Var, NaN when there is no closed form
  std::function<Estimate(std::uint64_t seed)> run;
};
}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 400;
  const std::uint64_t n = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1000;
  const Box box(1);
  const auto f = [](std::span<const double> x) { return f1(x[0]); };
  const auto g = [](std::span<const double> x) { return 1.0 + x[0]; };
  const Tech linear(Fn([](double x) { return 0.5 + x; }),
                    Fn([](double u) { return 0.5 * (std::sqrt(1 + 8 * u) - 1); }));
  const Tech uniform(Fn([](double) { return 1.0; }), Fn([](double u) { return u; }));
  const std::vector<Tech> pair = {linear, uniform};
  const std::array<std::uint64_t, 2> counts = {n / 2, n - n / 2};
  auto opts = [](std::uint64_t seed) {
    RunOptions o;
    o.seed = seed;
    o.threads = 1;
    return o;
  };
  const double var_f = quad([](double x) { return f1(x) * f1(x); }) - kI * kI;
  // Stratified, m per stratum over M strata: N·Var = (1/M) Σ_j σ_j² with σ_j² the variance of f
  // over stratum j (each of width 1/M).
  auto strata_variance = [](int m_strata) {
    double s = 0;
    for (int j = 0; j < m_strata; ++j) {
      const double a = double(j) / m_strata, b = double(j + 1) / m_strata, w = b - a;
      const double mean = quad(f1, a, b) / w,
                   sq = quad([](double x) { return f1(x) * f1(x); }, a, b) / w;
      s += sq - mean * mean;
    }
    return s / m_strata;
  };
  auto mis_variance = [&](const mis::Heuristic& h) {
    double total = 0;
    const double share[] = {double(counts[0]) / n, double(counts[1]) / n};
    for (int i = 0; i < 2; ++i) {
      auto y = [&](double x) {
        const double xs[] = {x};
        const double q[] = {counts[0] * pair[0].pdf(xs), counts[1] * pair[1].pdf(xs)};
        return h.weight(i, q, share) * f1(x) / pair[i].pdf(xs);
      };
      const double m1 =
          quad([&](double x) { return y(x) * pair[i].pdf(std::span<const double>(&x, 1)); });
      const double m2 =
          quad([&](double x) { return y(x) * y(x) * pair[i].pdf(std::span<const double>(&x, 1)); });
      total += (m2 - m1 * m1) / double(counts[i]);
    }
    return total * double(n);
  };
  const double cov_fg = quad([](double x) { return f1(x) * (1 + x); }) - kI * 1.5;
  const double var_g = 1.0 / 12.0;
  const double p = 0.5;

  std::vector<Row> rows = {
      {"crude", "∫f² − I²", var_f, [&](std::uint64_t s) { return crude(f, box, n, opts(s)); }},
      {"stratified (m = 2)", "(1/M) Σ σ_j²", strata_variance(int(n / 2)),
       [&](std::uint64_t s) {
         return stratified(f, box, StratifiedDesign{std::uint32_t(n / 2), 2, 0}, opts(s));
       }},
      {"latin hypercube", "(1/N) Σ σ_j² (1-D: one per stratum)", strata_variance(int(n / 10)) / 1.0,
       [&](std::uint64_t s) { return latin_hypercube(f, box, n / 10, 10, opts(s)); }},
      {"importance p = (1+2x)/2", "∫f²/p − I²",
       quad([&](double x) { return f1(x) * f1(x) / (0.5 + x); }) - kI * kI,
       [&](std::uint64_t s) { return importance(f, linear, n, opts(s)); }},
      {"MIS balance (p, uniform)", "Σ_i (N/n_i) Var_i[w_i f/p_i]", mis_variance(mis::balance()),
       [&](std::uint64_t s) {
         return mis_multi_sample(f, std::span<const Tech>(pair), counts, mis::balance(), opts(s));
       }},
      {"MIS power β=2", "Σ_i (N/n_i) Var_i[w_i f/p_i]", mis_variance(mis::power()),
       [&](std::uint64_t s) {
         return mis_multi_sample(f, std::span<const Tech>(pair), counts, mis::power(), opts(s));
       }},
      {"MIS maximum", "Σ_i (N/n_i) Var_i[w_i f/p_i]", mis_variance(mis::maximum()),
       [&](std::uint64_t s) {
         return mis_multi_sample(f, std::span<const Tech>(pair), counts, mis::maximum(), opts(s));
       }},
      {"MIS average", "Σ_i (N/n_i) Var_i[w_i f/p_i]", mis_variance(mis::average()),
       [&](std::uint64_t s) {
         return mis_multi_sample(f, std::span<const Tech>(pair), counts, mis::average(), opts(s));
       }},
      {"control g = 1+x, c = 1", "Var(f − g)", var_f - 2 * cov_fg + var_g,
       [&](std::uint64_t s) { return control_variate(f, g, 1.5, box, n, opts(s)).estimate; }},
      {"control, regression ĉ", "(1 − ρ²) Var f", var_f - cov_fg * cov_fg / var_g,
       [&](std::uint64_t s) {
         return control_variate_regression(f, g, 1.5, box, n, opts(s)).estimate;
       }},
      {"roulette P = 0.5", "∫f²/P − I²", quad([](double x) { return f1(x) * f1(x); }) / p - kI * kI,
       [&](std::uint64_t s) { return russian_roulette(f, box, p, n, opts(s)); }},
      {"Halton (10 replicates)", "—", std::nan(""),
       [&](std::uint64_t s) {
         return quasi_monte_carlo(f, box, QmcSequence::halton, n / 10, 10, opts(s));
       }},
      {"Sobol-Owen (10 replicates)", "—", std::nan(""),
       [&](std::uint64_t s) {
         return quasi_monte_carlo(f, box, QmcSequence::sobol, n / 10, 10, opts(s));
       }},
  };

  std::printf(
      "f(x) = e^x on [0,1], N = %llu samples per estimate, %d independent estimates each.\n\n",
      static_cast<unsigned long long>(n), runs);
  std::printf(
      "| estimator | N·Var closed form | formula | N·Var measured (spread of runs) | N·SE² "
      "reported (mean) | mean − I (in SE of mean) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    Accumulator values, reported;
    for (int k = 0; k < runs; ++k) {
      const Estimate e = r.run(1000 + k);
      values.add(e.value);
      reported.add(e.variance_of_mean());
    }
    char closed[32];
    if (std::isnan(r.closed))
      std::snprintf(closed, sizeof closed, "—");
    else
      std::snprintf(closed, sizeof closed, "%.4g", r.closed);
    std::printf("| %s | %s | %s | %.4g | %.4g | %+.2f |\n", r.name.c_str(), closed,
                r.formula.c_str(), values.variance() * double(n), reported.mean() * double(n),
                (values.mean() - kI) / values.standard_error());
  }
  return 0;
}
