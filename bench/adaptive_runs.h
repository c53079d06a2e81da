// The runs behind adaptive_compare's tables (adaptive_compare.cpp, adaptive_policies.h): one
// method on one integrand of bench/genz.h at one budget and seed, single-threaded, and the
// summary of a cell's runs — median |error|, median σ̂, coverage (|error| < 2σ̂), times.
// GSL runs with its default parameters; its VEGAS gets N/5 calls per call of
// gsl_monte_vegas_integrate (it runs its default 5 iterations of that many calls), and every
// method's evaluations are counted by a wrapper.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "genz.h"
#include "mc/adaptive/miser.h"
#include "mc/adaptive/vegas.h"
#include "mc/parallel.h"

#ifdef RULETA_HAVE_GSL
#include <gsl/gsl_monte_miser.h>
#include <gsl/gsl_monte_plain.h>
#include <gsl/gsl_monte_vegas.h>
#include <gsl/gsl_rng.h>
#endif

namespace ruleta::bench {

// printf to stdout and, when `also` is open, to it.
[[gnu::format(printf, 2, 3)]] inline void print_to(std::FILE* also, const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::vprintf(format, args);
  va_end(args);
  if (also) {
    va_start(args, format);
    std::vfprintf(also, format, args);
    va_end(args);
  }
}

struct Run {
  double error, sigma, seconds;
  std::uint64_t evaluations;
  bool flagged;
};

struct Summary {
  double median_error = 0, median_sigma = 0, coverage = 0, median_seconds = 0, evals_per_second = 0;
  int flagged = 0, kept = 0, covered = 0;
  int covered_all = 0;  // runs within 2σ̂, flagged ones included (their σ̂ carries the Birge ratio)
  double sum_z2 = 0;  // Σ (error/σ̂)² over the kept runs
  std::uint64_t evaluations = 0;
};

// P(X/n < 0.9) for X ~ Binomial(n, p): the chance that a cell of n honest runs, each covered
// with probability p, shows coverage below 90 %.
inline double chance_below_90(int n, double p) {
  double total = 0;
  for (int k = 0; k <= n; ++k) {
    if (!(static_cast<double>(k) < 0.9 * n)) break;
    total += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                      k * std::log(p) + (n - k) * std::log1p(-p));
  }
  return total;
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline Summary summarise(const std::vector<Run>& runs) {
  Summary s;
  std::vector<double> err, sec, sig;
  int covered = 0;
  double evals = 0, time = 0;
  for (const Run& r : runs) {
    err.push_back(r.error);
    sec.push_back(r.seconds);
    sig.push_back(r.sigma);
    evals += static_cast<double>(r.evaluations);
    time += r.seconds;
    if (std::abs(r.error) < 2.0 * r.sigma) ++s.covered_all;
    if (r.flagged) {
      ++s.flagged;
      continue;
    }
    ++s.kept;
    if (std::abs(r.error) < 2.0 * r.sigma) ++covered;
    s.sum_z2 += r.sigma > 0 ? (r.error / r.sigma) * (r.error / r.sigma)
                            : std::numeric_limits<double>::infinity();
  }
  for (double& e : err) e = std::abs(e);
  s.median_error = median(err);
  s.median_seconds = median(sec);
  s.median_sigma = median(sig);
  s.covered = covered;
  s.coverage = s.kept > 0 ? static_cast<double>(covered) / s.kept : std::nan("");
  s.evals_per_second = time > 0 ? evals / time : 0;
  s.evaluations = static_cast<std::uint64_t>(evals / static_cast<double>(runs.size()));
  return s;
}

#ifdef RULETA_HAVE_GSL
struct GslContext {
  const TestFunction* f;
  std::uint64_t count = 0;
};
inline double gsl_integrand(double* x, size_t dim, void* p) {
  auto* c = static_cast<GslContext*>(p);
  ++c->count;
  return (*c->f)(std::span<const double>(x, dim));
}

enum class GslMethod { vegas, miser, plain };

inline Run run_gsl(GslMethod m, const TestFunction& f, std::uint64_t n, std::uint64_t seed) {
  const std::size_t d = f.dim();
  std::vector<double> lo(d, 0.0), hi(d, 1.0);
  GslContext ctx{&f};
  gsl_monte_function g{&gsl_integrand, d, &ctx};
  gsl_rng* r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, static_cast<unsigned long>(seed));
  double value = 0, err = 0;
  bool flagged = false;
  mc::Stopwatch clock;
  if (m == GslMethod::vegas) {
    gsl_monte_vegas_state* s = gsl_monte_vegas_alloc(d);
    gsl_monte_vegas_params params;
    gsl_monte_vegas_params_get(s, &params);
    gsl_monte_vegas_integrate(&g, lo.data(), hi.data(), d, n / params.iterations, r, s, &value,
                              &err);
    flagged = !(gsl_monte_vegas_chisq(s) < 2.0);
    gsl_monte_vegas_free(s);
  } else if (m == GslMethod::miser) {
    gsl_monte_miser_state* s = gsl_monte_miser_alloc(d);
    gsl_monte_miser_integrate(&g, lo.data(), hi.data(), d, n, r, s, &value, &err);
    gsl_monte_miser_free(s);
  } else {
    gsl_monte_plain_state* s = gsl_monte_plain_alloc(d);
    gsl_monte_plain_integrate(&g, lo.data(), hi.data(), d, n, r, s, &value, &err);
    gsl_monte_plain_free(s);
  }
  const double seconds = clock.seconds();
  gsl_rng_free(r);
  return {value - f.exact(), err, seconds, ctx.count, flagged};
}
#endif

// Ruleta's VEGAS+ with options `o` (evaluations, seed and threads set here). With `dump`, one
// line per run: integrand, d, N, seed, exact, then per iteration: value σ evaluations warm-up
// hypercubes Ĝ (the Neyman gain measured after it) ν (Satterthwaite dof of σ²) V_plain (plain
// Monte Carlo's variance per evaluation, estimated from its points); then "R", the combined
// value and σ̂, and whether the run was flagged and fell back (0/1).
inline Run run_vegas(const TestFunction& f, std::uint64_t n, std::uint64_t seed, mc::VegasOptions o,
                     std::FILE* dump = nullptr) {
  o.evaluations = n;
  o.seed = seed;
  o.threads = 1;
  const mc::Box box(f.dim());
  const auto r = mc::vegas(f, box, o);
  if (dump) {
    std::fprintf(dump, "%s %zu %llu %llu %.17g", f.name().c_str(), f.dim(),
                 static_cast<unsigned long long>(n), static_cast<unsigned long long>(seed),
                 f.exact());
    for (const auto& it : r.per_iteration)
      std::fprintf(dump, " %.17g %.17g %llu %d %llu %.6g %.6g %.6g", it.value, it.standard_error,
                   static_cast<unsigned long long>(it.evaluations), it.warmup ? 1 : 0,
                   static_cast<unsigned long long>(it.hypercubes), it.neyman_gain, it.variance_dof,
                   it.plain_variance);
    std::fprintf(dump, " R %.17g %.17g %d %d\n", r.estimate.value, r.estimate.standard_error,
                 r.suspect ? 1 : 0, r.uniform_fallback ? 1 : 0);
  }
  return {r.estimate.value - f.exact(), r.estimate.standard_error, r.estimate.seconds,
          r.estimate.evaluations, r.suspect};
}

inline Run run_miser(const TestFunction& f, std::uint64_t n, std::uint64_t seed) {
  mc::MiserOptions o;
  o.evaluations = n;
  o.seed = seed;
  o.threads = 1;
  const mc::Box box(f.dim());
  const auto r = mc::miser(f, box, o);
  return {r.estimate.value - f.exact(), r.estimate.standard_error, r.estimate.seconds,
          r.estimate.evaluations, false};
}

}  // namespace ruleta::bench
