// The chi-square goodness-of-fit harness: one test for every sampling routine in Ruleta
// (warps, distributions, importance techniques, BSDFs, lights, shapes and the pixel filters),
// in the style of Mitsuba's ChiSquareTest.
//
// A *domain* says where samples live and how to cut it into cells: it maps each point to a
// parameter rectangle (an interval, a square, (r², φ) for the disk, (cosθ, φ) for the sphere,
// …) cut into nx × ny cells, together with the Jacobian of its measure. An *adapter* is a pair
//   sample(u) -> Point or std::optional<Point>   (u: Vec2, or RandomStream& to draw freely)
//   pdf(Point) -> double                         (in the domain's measure)
// The harness
//   1. integrates the pdf over every cell by nested adaptive Simpson quadrature in the
//      domain's measure, giving the expected counts E_c = N ∫_cell p dμ and the total ∫ p dμ;
//   2. draws N samples (RandomStream(seed, 0)) and histograms them into the same cells;
//   3. pools cells with E_c < 5 (sorted by E_c, merged until each pool reaches 5), forms
//      X² = Σ (O − E)²/E over the groups with dof = groups − 1 and p = Q(dof/2, X²/2);
//   4. passes when p > α_test with α_test = 1 − (1 − α)^{1/m} (Šidák; m = subtests, α = 1e−6
//      by default), so a correct sampler fails with probability ≤ α per test case — and also
//      checks that ∫ p dμ = 1, that no sample falls outside the domain or into a cell whose
//      expected count is 0, and that p is finite and ≥ 0.
// A discrete (delta) part or absorbed samples: with options.discrete_part, the adapter may
// return std::nullopt for samples that did not land in the continuous part; they are counted in
// one extra cell whose expected count is N (1 − ∫ p dμ). Without it, nullopt is a failure.
//
// Adding a domain: a struct with `using Point`, `grid()` (the parameter rectangle and its cell
// counts), `parameter(Point) -> std::optional<Vec2>` (nullopt outside the support),
// `point(Vec2) -> Point`, `jacobian(Vec2) -> double` (dμ = J ds₁ ds₂) and `name()`.
//
// Set RULETA_CHI2_VERBOSE=1 to print a one-line summary of every run (passing ones too).
//
// Usage:
//   auto r = chi_square_test(SphereDomain(20, 40),
//                            [](Vec2 u) { return square_to_uniform_sphere(u); },
//                            [](Vec3 w) { return uniform_sphere_pdf_solid_angle(w); });
//   EXPECT_TRUE(r.passed()) << r.report();
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "mc/rng.h"
#include "mc/statistics.h"
#include "mc/vector.h"

namespace ruleta::test {

using mc::Vec2;
using mc::Vec3;

// ---- Domains --------------------------------------------------------------------------------

// The parameter rectangle [lower, upper] cut into nx × ny cells (x inner, y outer).
struct Grid {
  Vec2 lower, upper;
  std::size_t nx = 1, ny = 1;
};

// [a, b] in length measure; Point = double.
struct IntervalDomain {
  using Point = double;
  double a = 0.0, b = 1.0;
  std::size_t cells = 64;
  IntervalDomain(double a_, double b_, std::size_t cells_) : a(a_), b(b_), cells(cells_) {}
  Grid grid() const { return {{a, 0.0}, {b, 1.0}, cells, 1}; }
  std::optional<Vec2> parameter(double x) const {
    if (!(x >= a && x <= b)) return std::nullopt;
    return Vec2{x, 0.5};
  }
  double point(Vec2 s) const { return s.x; }
  double jacobian(Vec2) const { return 1.0; }
  std::string name() const { return "interval"; }
};

// The rectangle [lower, upper] in area measure; Point = Vec2.
struct SquareDomain {
  using Point = Vec2;
  Vec2 lower{0.0, 0.0}, upper{1.0, 1.0};
  std::size_t nx = 32, ny = 32;
  SquareDomain(Vec2 lo, Vec2 hi, std::size_t nx_, std::size_t ny_)
      : lower(lo), upper(hi), nx(nx_), ny(ny_) {}
  Grid grid() const { return {lower, upper, nx, ny}; }
  std::optional<Vec2> parameter(Vec2 p) const {
    if (!(p.x >= lower.x && p.x <= upper.x && p.y >= lower.y && p.y <= upper.y))
      return std::nullopt;
    return p;
  }
  Vec2 point(Vec2 s) const { return s; }
  double jacobian(Vec2) const { return 1.0; }
  std::string name() const { return "square"; }
};

// The unit disk in area measure, cut in (r², φ): dA = r dr dφ = ½ d(r²) dφ, so the cells are
// equal-area rings × wedges and the disk's boundary is a grid line (no straddling cells).
struct DiskDomain {
  using Point = Vec2;
  std::size_t n_radial = 16, n_angular = 32;
  DiskDomain(std::size_t nr, std::size_t na) : n_radial(nr), n_angular(na) {}
  Grid grid() const {
    return {{0.0, -std::numbers::pi}, {1.0, std::numbers::pi}, n_radial, n_angular};
  }
  std::optional<Vec2> parameter(Vec2 p) const {
    const double r2 = p.x * p.x + p.y * p.y;
    if (!(r2 <= 1.0 + 1e-12)) return std::nullopt;  // NaN fails too
    return Vec2{std::min(r2, 1.0), std::atan2(p.y, p.x)};
  }
  Vec2 point(Vec2 s) const {
    const double r = std::sqrt(s.x);
    return {r * std::cos(s.y), r * std::sin(s.y)};
  }
  double jacobian(Vec2) const { return 0.5; }
  std::string name() const { return "disk"; }
};

// The reference triangle {b0, b1 ≥ 0, b0 + b1 ≤ 1} of barycentrics (b0, b1), in area measure of
// the (b0, b1) plane, cut in Duffy coordinates s = b0 + b1, t = b1/s: b0 = s(1 − t), b1 = s t,
// dA = s ds dt. The triangle's edges are grid lines.
struct TriangleDomain {
  using Point = Vec2;
  std::size_t n_s = 24, n_t = 24;
  TriangleDomain(std::size_t ns, std::size_t nt) : n_s(ns), n_t(nt) {}
  Grid grid() const { return {{0.0, 0.0}, {1.0, 1.0}, n_s, n_t}; }
  std::optional<Vec2> parameter(Vec2 b) const {
    constexpr double slack = 1e-12;
    if (!(b.x >= -slack && b.y >= -slack && b.x + b.y <= 1.0 + slack)) return std::nullopt;
    const double s = std::clamp(b.x + b.y, 0.0, 1.0);
    const double t = s > 0.0 ? std::clamp(std::max(b.y, 0.0) / s, 0.0, 1.0) : 0.0;
    return Vec2{s, t};
  }
  Vec2 point(Vec2 st) const { return {st.x * (1.0 - st.y), st.x * st.y}; }
  double jacobian(Vec2 st) const { return st.x; }
  std::string name() const { return "triangle"; }
};

// Unit directions with z ∈ [z_min, z_max] in solid-angle measure, cut in (z = cosθ, φ):
// dω = dz dφ (Archimedes), so equal cells have equal solid angle. The full sphere is
// SphereDomain(nz, nφ); the upper hemisphere SphereDomain(nz, nφ, 0, 1); a cap about +z
// SphereDomain(nz, nφ, cosθmax, 1). Points that are not unit vectors are outside.
struct SphereDomain {
  using Point = Vec3;
  std::size_t nz = 20, nphi = 40;
  double z_min = -1.0, z_max = 1.0;
  SphereDomain(std::size_t nz_, std::size_t nphi_, double zmin = -1.0, double zmax = 1.0)
      : nz(nz_), nphi(nphi_), z_min(zmin), z_max(zmax) {}
  Grid grid() const { return {{z_min, -std::numbers::pi}, {z_max, std::numbers::pi}, nz, nphi}; }
  std::optional<Vec2> parameter(Vec3 w) const {
    if (!(std::abs(mc::length(w) - 1.0) <= 1e-9)) return std::nullopt;
    if (!(w.z >= z_min && w.z <= z_max)) return std::nullopt;
    return Vec2{w.z, std::atan2(w.y, w.x)};
  }
  Vec3 point(Vec2 s) const {
    const double r = std::sqrt(std::max(0.0, (1.0 - s.x) * (1.0 + s.x)));
    return {r * std::cos(s.y), r * std::sin(s.y), s.x};
  }
  double jacobian(Vec2) const { return 1.0; }
  std::string name() const {
    return (z_min == -1.0 && z_max == 1.0)  ? "sphere"
           : (z_min == 0.0 && z_max == 1.0) ? "hemisphere"
                                            : "spherical zone";
  }
};

// ---- Options and result ---------------------------------------------------------------------

struct ChiSquareOptions {
  std::uint64_t samples = 1'000'000;
  std::uint64_t seed = 1;
  double alpha = 1e-6;         // false-alarm rate of the whole test case
  double subtests = 1;         // runs in this test case: each uses the Šidák-corrected level
  double min_expected = 5.0;   // pool cells whose expected count is below this
  bool discrete_part = false;  // nullopt samples are a delta part of mass 1 − ∫p (see top)
  // |∫p dμ − 1| allowed. The quadrature targets an absolute error of 1e−9 in probability
  // (spread over the cells); at a jump of the pdf inside a cell the bisection stops at depth
  // 40 (inner) / 30 (outer), leaving ≲ 2⁻³⁰ of that cell's mass. 1e−5 is far above both, and
  // far below what the chi-square test alone resolves (a scale error ε gives X² ≈ N ε², so
  // N = 10⁶ samples only see ε ≳ 1e−2).
  double integral_tolerance = 1e-5;
};

struct ChiSquareResult {
  std::string name;
  std::uint64_t samples = 0;
  std::uint64_t outside = 0;   // samples outside the domain or not finite
  std::uint64_t absorbed = 0;  // nullopt samples (discrete part / failures)
  Grid grid;
  bool residual_cell = false;  // the last entry of observed/expected is the discrete part
  std::vector<double> observed, expected;
  std::uint64_t hits_in_empty_cells = 0;  // samples in cells with expected count 0
  double pdf_integral = 0.0;
  double quadrature_error = 0.0;             // estimate (Richardson differences), in probability
  std::uint64_t quadrature_evaluations = 0;  // pdf calls spent on the expected counts
  std::uint64_t bad_pdf_values = 0;          // negative or NaN pdf values met by the quadrature
  std::size_t groups = 0;                    // cells after pooling
  double statistic = 0.0, dof = 0.0, p_value = 1.0, alpha_test = 1e-6;
  std::vector<std::string> failures;

  bool passed() const { return failures.empty(); }
  std::string report() const;
};

namespace chi_square_detail {

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

// Adaptive Simpson quadrature with a bisection depth limit and an evaluation budget.
// The tolerance halves with each bisection; at a jump of the integrand it can never be met, so
// the bisection stops at `depth` leaving an error ~ jump · width · 2^−depth. The budget bounds
// the work for pathological integrands (estimates are then accepted as they are).
struct Simpson {
  int depth = 40;
  std::uint64_t budget = 400000;  // evaluations per call of integrate()
  std::uint64_t evaluations = 0;  // in total, over all calls
  double error = 0.0;             // Σ |S₂ − S₁|/15 of the accepted intervals (an estimate)

  // ∫_a^b f with absolute tolerance tol: 4 panels first (so narrow features are seen), each
  // refined adaptively. The outer end points are moved inwards by 1e−10 of the width, so a
  // jump of the integrand exactly at a cell boundary (an empty neighbour cell, a hemisphere's
  // equator) is never sampled from the wrong side: an empty cell integrates to exactly 0.
  template <class F>
  double integrate(F&& f, double a, double b, double tol) {
    constexpr int panels = 4;
    limit_ = evaluations + budget;
    const double inset = 1e-10 * (b - a);
    const double h = (b - a) / panels;
    double total = 0.0;
    double x0 = a, f0 = f(a + inset);
    ++evaluations;
    for (int k = 0; k < panels; ++k) {
      const bool last = k + 1 == panels;
      const double x1 = last ? b : a + (k + 1) * h;
      const double xm = 0.5 * (x0 + x1);
      const double fm = f(xm), f1 = f(last ? b - inset : x1);
      evaluations += 2;
      const double whole = (x1 - x0) / 6.0 * (f0 + 4.0 * fm + f1);
      total += recurse(f, x0, x1, f0, fm, f1, whole, tol / panels, 0);
      x0 = x1;
      f0 = f1;
    }
    return total;
  }

 private:
  template <class F>
  double recurse(F& f, double a, double b, double fa, double fm, double fb, double whole,
                 double tol, int level) {
    const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    const double flm = f(lm), frm = f(rm);
    evaluations += 2;
    const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
    const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    const double delta = left + right - whole;
    if (level >= depth || evaluations >= limit_ || std::abs(delta) <= 15.0 * tol) {
      error += std::abs(delta) / 15.0;
      return left + right + delta / 15.0;  // Richardson: exact for quintics
    }
    return recurse(f, a, m, fa, flm, fm, left, 0.5 * tol, level + 1) +
           recurse(f, m, b, fm, frm, fb, right, 0.5 * tol, level + 1);
  }

  std::uint64_t limit_ = 0;
};

inline std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

// Pools, computes X² and the p-value, and records failures.
inline void finish(ChiSquareResult& r, const ChiSquareOptions& opt) {
  r.alpha_test = mc::sidak_alpha(opt.alpha, std::max(1.0, opt.subtests));
  if (r.outside > 0)
    r.failures.push_back(std::to_string(r.outside) +
                         " samples fell outside the domain (or were NaN)");
  if (r.bad_pdf_values > 0)
    r.failures.push_back(std::to_string(r.bad_pdf_values) +
                         " pdf evaluations were negative or NaN");
  if (r.hits_in_empty_cells > 0)
    r.failures.push_back(std::to_string(r.hits_in_empty_cells) +
                         " samples landed in cells where the pdf integrates to 0");
  const double tol = opt.integral_tolerance;
  if (opt.discrete_part ? !(r.pdf_integral <= 1.0 + tol && r.pdf_integral >= -tol)
                        : !(std::abs(r.pdf_integral - 1.0) <= tol))
    r.failures.push_back(
        format("the pdf integrates to %.9g over the domain (tolerance %.1g)", r.pdf_integral, tol));
  if (!opt.discrete_part && r.absorbed > 0)
    r.failures.push_back(std::to_string(r.absorbed) +
                         " samples returned no point (set discrete_part if that is a delta part)");

  // Groups: cells sorted by expectation; low ones merged until each pool reaches min_expected.
  std::vector<std::size_t> order;
  for (std::size_t c = 0; c < r.expected.size(); ++c)
    if (r.expected[c] > 0.0) order.push_back(c);
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return r.expected[i] < r.expected[j]; });
  std::vector<std::pair<double, double>> groups;  // (observed, expected)
  double pool_o = 0.0, pool_e = 0.0;
  for (std::size_t c : order) {
    if (r.expected[c] < opt.min_expected) {
      pool_o += r.observed[c];
      pool_e += r.expected[c];
      if (pool_e >= opt.min_expected) {
        groups.emplace_back(pool_o, pool_e);
        pool_o = pool_e = 0.0;
      }
    } else {
      groups.emplace_back(r.observed[c], r.expected[c]);
    }
  }
  if (pool_e > 0.0) {
    if (groups.empty()) {
      groups.emplace_back(pool_o, pool_e);
    } else {  // a leftover pool below min_expected joins the smallest group
      groups.front().first += pool_o;
      groups.front().second += pool_e;
    }
  }
  r.groups = groups.size();
  r.statistic = 0.0;
  for (const auto& [o, e] : groups) r.statistic += (o - e) * (o - e) / e;
  r.dof = static_cast<double>(groups.size()) - 1.0;
  if (r.dof < 1.0) {
    r.failures.push_back("fewer than two cells with a positive expected count: no test");
    r.p_value = 0.0;
    return;
  }
  r.p_value = mc::chi_square_survival(r.statistic, r.dof);
  if (!(r.p_value > r.alpha_test))
    r.failures.push_back(format("chi-square rejects the pdf: X² = %.6g with %.0f dof, p = %.3g",
                                r.statistic, r.dof, r.p_value) +
                         format(" < α = %.3g", r.alpha_test));
  if (const char* v = std::getenv("RULETA_CHI2_VERBOSE"); v && *v && *v != '0')
    std::fprintf(stderr,
                 "[chi2] %-14s %s  X²=%.1f dof=%.0f p=%.3g  ∫p=%.10f  quadrature evals=%.0f\n",
                 r.name.c_str(), r.passed() ? "pass" : "FAIL", r.statistic, r.dof, r.p_value,
                 r.pdf_integral, static_cast<double>(r.quadrature_evaluations));
}

}  // namespace chi_square_detail

// Expected probabilities per cell: ∫_cell pdf dμ by nested adaptive Simpson (inner over the
// parameter x, outer over y). Fills expected (as probabilities), pdf_integral, quadrature_error
// and bad_pdf_values of `r`.
template <class Domain, class Pdf>
void integrate_cells(const Domain& domain, Pdf&& pdf, ChiSquareResult& r) {
  const Grid g = domain.grid();
  r.grid = g;
  const std::size_t cells = g.nx * g.ny;
  r.expected.assign(cells, 0.0);
  const double hx = (g.upper.x - g.lower.x) / static_cast<double>(g.nx);
  const double hy = (g.upper.y - g.lower.y) / static_cast<double>(g.ny);
  const double tol_cell = 1e-9 / static_cast<double>(cells);  // absolute, in probability
  auto density = [&](double sx, double sy) {
    const Vec2 s{sx, sy};
    const double p = static_cast<double>(pdf(domain.point(s)));
    if (!(p >= 0.0)) {  // negative or NaN
      ++r.bad_pdf_values;
      return 0.0;
    }
    return p * domain.jacobian(s);
  };
  // Nested: the inner integral over x is ten times more accurate per unit of y than the outer
  // tolerance, so its residual errors (≤ jump · width · 2⁻⁴⁰ at a jump) do not look like
  // structure to the outer integration over y.
  chi_square_detail::Simpson outer, inner;
  outer.depth = 30;
  outer.budget = 1000;  // inner integrals per cell
  inner.depth = 40;
  inner.budget = 2000;  // pdf evaluations per inner integral
  double total = 0.0;
  for (std::size_t j = 0; j < g.ny; ++j) {
    const double y0 = g.lower.y + hy * static_cast<double>(j),
                 y1 = (j + 1 == g.ny) ? g.upper.y : y0 + hy;
    for (std::size_t i = 0; i < g.nx; ++i) {
      const double x0 = g.lower.x + hx * static_cast<double>(i),
                   x1 = (i + 1 == g.nx) ? g.upper.x : x0 + hx;
      auto along_x = [&](double y) {
        return inner.integrate([&](double x) { return density(x, y); }, x0, x1,
                               0.1 * tol_cell / (y1 - y0));
      };
      const double v = outer.integrate(along_x, y0, y1, tol_cell);
      r.expected[j * g.nx + i] = v;
      total += v;
    }
  }
  r.quadrature_error = outer.error;
  r.quadrature_evaluations = inner.evaluations;
  r.pdf_integral = total;
}

// The chi-square test of `sample` against `pdf` on `domain` (see the top of this file).
template <class Domain, class Sample, class Pdf>
ChiSquareResult chi_square_test(const Domain& domain, Sample&& sample, Pdf&& pdf,
                                const ChiSquareOptions& opt = {}, std::string name = {}) {
  using Point = typename Domain::Point;
  ChiSquareResult r;
  r.name = name.empty() ? domain.name() : std::move(name);
  r.samples = opt.samples;
  integrate_cells(domain, pdf, r);
  const Grid g = r.grid;
  const std::size_t cells = g.nx * g.ny;
  const double N = static_cast<double>(opt.samples);
  for (double& e : r.expected) e *= N;
  r.observed.assign(cells, 0.0);
  std::uint64_t absorbed = 0;

  mc::RandomStream rng(opt.seed, 0);
  const double sx = static_cast<double>(g.nx) / (g.upper.x - g.lower.x);
  const double sy = static_cast<double>(g.ny) / (g.upper.y - g.lower.y);
  for (std::uint64_t k = 0; k < opt.samples; ++k) {
    auto drawn = [&] {
      if constexpr (std::is_invocable_v<Sample&, Vec2>) {
        const double u0 = rng.uniform(), u1 = rng.uniform();
        return sample(Vec2{u0, u1});
      } else {
        return sample(rng);
      }
    }();
    std::optional<Point> p;
    if constexpr (chi_square_detail::is_optional<decltype(drawn)>::value) {
      p = drawn;
    } else {
      p = static_cast<Point>(drawn);
    }
    if (!p) {
      ++absorbed;
      continue;
    }
    const std::optional<Vec2> s = domain.parameter(*p);
    if (!s || !std::isfinite(s->x) || !std::isfinite(s->y)) {
      ++r.outside;
      continue;
    }
    const double fx = (s->x - g.lower.x) * sx, fy = (s->y - g.lower.y) * sy;
    const std::size_t i = fx > 0.0 ? static_cast<std::size_t>(std::min(fx, g.nx - 1.0)) : 0;
    const std::size_t j = fy > 0.0 ? static_cast<std::size_t>(std::min(fy, g.ny - 1.0)) : 0;
    r.observed[j * g.nx + i] += 1.0;
  }
  // Exactly 0: the quadrature never evaluates the pdf on a cell's boundary, so a cell with no
  // support integrates to 0; cells with a sliver of support get a tiny E and are pooled.
  for (std::size_t c = 0; c < cells; ++c)
    if (r.expected[c] == 0.0 && r.observed[c] > 0.0)
      r.hits_in_empty_cells += static_cast<std::uint64_t>(r.observed[c]);
  r.absorbed = absorbed;
  if (opt.discrete_part) {
    r.residual_cell = true;
    r.observed.push_back(static_cast<double>(absorbed));
    r.expected.push_back(std::max(0.0, N * (1.0 - r.pdf_integral)));
    if (r.expected.back() == 0.0 && absorbed > 0) r.hits_in_empty_cells += absorbed;
  }
  chi_square_detail::finish(r, opt);
  return r;
}

// Frequencies of a discrete sampler over outcomes 0..n−1 against its pmf:
//   sample(u) -> index  (u: double in [0,1), or RandomStream&),  pmf(index) -> probability.
// Checks Σ pmf = 1 (to 1e−9: a sum of n rounded terms) and no index ≥ n, then the same pooled
// chi-square test as above.
template <class Sample, class Pmf>
ChiSquareResult chi_square_discrete_test(std::size_t n, Sample&& sample, Pmf&& pmf,
                                         ChiSquareOptions opt = {}, std::string name = "discrete") {
  ChiSquareResult r;
  r.name = std::move(name);
  r.samples = opt.samples;
  r.grid = {{0.0, 0.0}, {static_cast<double>(n), 1.0}, n, 1};
  r.expected.resize(n);
  r.observed.assign(n, 0.0);
  const double N = static_cast<double>(opt.samples);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double p = static_cast<double>(pmf(i));
    if (!(p >= 0.0)) ++r.bad_pdf_values;
    r.expected[i] = p >= 0.0 ? N * p : 0.0;
    total += p >= 0.0 ? p : 0.0;
  }
  r.pdf_integral = total;
  mc::RandomStream rng(opt.seed, 0);
  for (std::uint64_t k = 0; k < opt.samples; ++k) {
    std::size_t index;
    if constexpr (std::is_invocable_v<Sample&, double>) {
      index = static_cast<std::size_t>(sample(rng.uniform()));
    } else {
      index = static_cast<std::size_t>(sample(rng));
    }
    if (index >= n) {
      ++r.outside;
      continue;
    }
    r.observed[index] += 1.0;
  }
  for (std::size_t c = 0; c < n; ++c)
    if (r.expected[c] == 0.0 && r.observed[c] > 0.0)
      r.hits_in_empty_cells += static_cast<std::uint64_t>(r.observed[c]);
  opt.integral_tolerance = std::min(opt.integral_tolerance, 1e-9);
  chi_square_detail::finish(r, opt);
  return r;
}

// ---- Report ---------------------------------------------------------------------------------

inline std::string ChiSquareResult::report() const {
  using chi_square_detail::format;
  std::ostringstream out;
  out << "chi-square test '" << name << "': " << (passed() ? "passed" : "FAILED") << "\n";
  out << "  samples " << samples << ", cells " << grid.nx << "x" << grid.ny
      << (residual_cell ? " + discrete part" : "") << ", groups after pooling " << groups << "\n";
  out << format("  X² = %.6g, dof = %.0f, p = %.4g", statistic, dof, p_value)
      << format(", alpha per test = %.3g\n", alpha_test);
  out << format("  pdf integral = %.12g (quadrature error estimate %.2g, %.0f pdf evaluations)\n",
                pdf_integral, quadrature_error, static_cast<double>(quadrature_evaluations));
  out << "  outside: " << outside << ", no point: " << absorbed
      << ", in zero-expectation cells: " << hits_in_empty_cells << "\n";
  for (const std::string& f : failures) out << "  failure: " << f << "\n";

  const std::size_t nx = grid.nx, ny = grid.ny, cells = nx * ny;
  if (cells == 0 || observed.size() < cells) return out.str();
  auto z = [&](std::size_t c) {
    return expected[c] > 0.0 ? (observed[c] - expected[c]) / std::sqrt(expected[c]) : 0.0;
  };
  if (nx <= 32 && cells <= 2048) {
    out << "  observed / expected per cell (rows: y cells from the lowest; columns: x cells)\n";
    for (std::size_t j = 0; j < ny; ++j) {
      out << "  o|";
      for (std::size_t i = 0; i < nx; ++i) out << format(" %7.0f", observed[j * nx + i]);
      out << "\n  e|";
      for (std::size_t i = 0; i < nx; ++i) out << format(" %7.1f", expected[j * nx + i]);
      out << "\n";
    }
  } else if (nx <= 160) {
    out << "  standardised residuals (O−E)/√E: '.' |z|<3, '+'/'-' 3..6, '#'/'=' >6, '!' O>0 with "
           "E=0\n";
    for (std::size_t j = 0; j < ny; ++j) {
      out << "  |";
      for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t c = j * nx + i;
        const double v = z(c);
        char ch = '.';
        if (expected[c] == 0.0)
          ch = observed[c] > 0.0 ? '!' : ' ';
        else if (std::abs(v) >= 6.0)
          ch = v > 0 ? '#' : '=';
        else if (std::abs(v) >= 3.0)
          ch = v > 0 ? '+' : '-';
        out << ch;
      }
      out << "|\n";
    }
  }
  std::vector<std::size_t> worst(cells);
  for (std::size_t c = 0; c < cells; ++c) worst[c] = c;
  const std::size_t shown = std::min<std::size_t>(10, cells);
  std::partial_sort(
      worst.begin(), worst.begin() + static_cast<std::ptrdiff_t>(shown), worst.end(),
      [&](std::size_t a, std::size_t b) {
        const double za = expected[a] > 0 ? std::abs(z(a)) : (observed[a] > 0 ? 1e300 : 0);
        const double zb = expected[b] > 0 ? std::abs(z(b)) : (observed[b] > 0 ? 1e300 : 0);
        return za > zb;
      });
  const double hx = (grid.upper.x - grid.lower.x) / static_cast<double>(nx);
  const double hy = (grid.upper.y - grid.lower.y) / static_cast<double>(ny);
  out << "  largest deviations:\n";
  for (std::size_t k = 0; k < shown; ++k) {
    const std::size_t c = worst[k], i = c % nx, j = c / nx;
    out << "    cell (" << i << "," << j << ")"
        << format(" x in [%.6g, %.6g]", grid.lower.x + hx * i, grid.lower.x + hx * (i + 1))
        << format(" y in [%.6g, %.6g]", grid.lower.y + hy * j, grid.lower.y + hy * (j + 1))
        << format(": observed %.0f, expected %.2f, z = %.2f\n", observed[c], expected[c], z(c));
  }
  if (residual_cell)
    out << format("  discrete part: observed %.0f, expected %.2f\n", observed.back(),
                  expected.back());
  return out.str();
}

}  // namespace ruleta::test
