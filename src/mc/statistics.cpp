#include "mc/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ruleta::mc {

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double tiny = 1e-300;  // Lentz's guard against division by zero
constexpr double log_sqrt_two_pi = 0.91893853320467274178;  // ½ ln 2π

void require(bool ok, const char* message) {
  if (!ok) throw std::invalid_argument(message);
}

// Φ⁻¹(p) for 0 < p ≤ ½ (so the answer is ≤ 0 and Φ is evaluated where it is accurate).
double lower_normal_quantile(double p) {
  if (p == 0.5) return 0.0;
  // Abramowitz & Stegun 26.2.23: the upper-tail point for tail probability p.
  const double t = std::sqrt(-2.0 * std::log(p));
  double x = -(t - (2.515517 + t * (0.802853 + t * 0.010328)) /
                       (1.0 + t * (1.432788 + t * (0.189269 + t * 0.001308))));
  // Halley's method on Φ(x) − p: with r = (Φ(x) − p)/φ(x), x ← x − r/(1 + x r/2).
  // r is formed in logs so that tiny p (φ(x) ~ 1e−300) neither overflows nor underflows.
  for (int k = 0; k < 6; ++k) {
    const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
    if (e == 0.0) break;
    const double r =
        std::copysign(std::exp(std::log(std::abs(e)) + 0.5 * x * x + log_sqrt_two_pi), e);
    const double step = r / (1.0 + 0.5 * x * r);
    x -= step;
    if (std::abs(step) <= 4.0 * eps * std::abs(x)) break;
  }
  return x;
}

// ln(xᵃ e⁻ˣ / Γ(a)) for a > 0, x > 0. For a ≥ 15, ln Γ(a) = (a − ½) ln a − a + ½ ln 2π + S(a)
// (Stirling, S to the a⁻⁹ term, error < 3e−16) so that
//   ln(xᵃe⁻ˣ/Γ(a)) = a ln(1 + d/a) − d + ½ ln a − ½ ln 2π − S(a),  d = x − a,
// which avoids the cancellation of a ln x − x − ln Γ(a) between terms of size a ln a.
double log_gamma_prefactor(double a, double x) {
  if (a < 15.0) return a * std::log(x) - x - std::lgamma(a);
  const double d = x - a;
  const double ia = 1.0 / a, ia2 = ia * ia;
  const double s =
      ia * (1.0 / 12.0 -
            ia2 * (1.0 / 360.0 - ia2 * (1.0 / 1260.0 - ia2 * (1.0 / 1680.0 - ia2 / 1188.0))));
  return a * std::log1p(d / a) - d + 0.5 * std::log(a) - log_sqrt_two_pi - s;
}

int iteration_limit(double a) { return 1000 + static_cast<int>(50.0 * std::sqrt(a)); }

// P(a,x) by its series, for x < a + 1:  P = xᵃe⁻ˣ/Γ(a) · Σ_{n≥0} xⁿ / (a (a+1) … (a+n)).
double gamma_p_series(double a, double x) {
  double term = 1.0 / a, sum = term, ap = a;
  const int limit = iteration_limit(a);
  for (int n = 0; n < limit; ++n) {
    ap += 1.0;
    term *= x / ap;
    sum += term;
    if (std::abs(term) < std::abs(sum) * eps) break;
  }
  return sum * std::exp(log_gamma_prefactor(a, x));
}

// Q(a,x) by Legendre's continued fraction, for x ≥ a + 1:
//   Q = xᵃe⁻ˣ/Γ(a) · 1/(x+1−a − 1(1−a)/(x+3−a − 2(2−a)/(x+5−a − …))), modified Lentz.
double gamma_q_continued_fraction(double a, double x) {
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  const int limit = iteration_limit(a);
  for (int i = 1; i < limit; ++i) {
    const double an = -static_cast<double>(i) * (static_cast<double>(i) - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < eps) break;
  }
  return h * std::exp(log_gamma_prefactor(a, x));
}

// Continued fraction of I_x(a,b) (modified Lentz), valid for x < (a+1)/(a+b+2).
double beta_continued_fraction(double a, double b, double x) {
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  const int limit = iteration_limit(std::max(a, b));
  for (int m = 1; m < limit; ++m) {
    const double dm = static_cast<double>(m), m2 = 2.0 * dm;
    double aa = dm * (b - dm) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + dm) * (qab + dm) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < eps) break;
  }
  return h;
}

// I_x(a,b) given both x and y = 1 − x (so callers can pass an accurate 1 − x).
double incomplete_beta(double a, double b, double x, double y) {
  if (x <= 0.0) return 0.0;
  if (y <= 0.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log(y);
  if (x < (a + 1.0) / (a + b + 2.0))
    return std::exp(log_front) * beta_continued_fraction(a, b, x) / a;
  return 1.0 - std::exp(log_front) * beta_continued_fraction(b, a, y) / b;
}

// Lower tail of Student's t for t ≤ 0: ½ I_{ν/(ν+t²)}(ν/2, ½), with 1 − x = t²/(ν+t²).
double student_t_lower_tail(double t, double dof) {
  const double t2 = t * t;
  return 0.5 * incomplete_beta(0.5 * dof, 0.5, dof / (dof + t2), t2 / (dof + t2));
}

// Density of Student's t.
double student_t_pdf(double t, double dof) {
  const double log_c = std::lgamma(0.5 * (dof + 1.0)) - std::lgamma(0.5 * dof) -
                       0.5 * std::log(dof * std::numbers::pi);
  return std::exp(log_c - 0.5 * (dof + 1.0) * std::log1p(t * t / dof));
}

}  // namespace

double normal_cdf(double x) {
  require(!std::isnan(x), "normal_cdf: x is NaN");
  return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

double normal_survival(double x) {
  require(!std::isnan(x), "normal_survival: x is NaN");
  return 0.5 * std::erfc(x / std::numbers::sqrt2);
}

double normal_quantile(double p) {
  require(p >= 0.0 && p <= 1.0, "normal_quantile: p must lie in [0, 1]");
  if (p == 0.0) return -std::numeric_limits<double>::infinity();
  if (p == 1.0) return std::numeric_limits<double>::infinity();
  // 1 − p is exact for p ≥ ½ (Sterbenz), so the upper half reuses the lower tail.
  return p <= 0.5 ? lower_normal_quantile(p) : -lower_normal_quantile(1.0 - p);
}

double regularized_gamma_p(double a, double x) {
  require(a > 0.0 && std::isfinite(a), "regularized_gamma_p: a must be positive and finite");
  require(x >= 0.0, "regularized_gamma_p: x must be non-negative");
  if (x == 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  if (x < a + 1.0) return std::min(1.0, gamma_p_series(a, x));
  return std::max(0.0, 1.0 - gamma_q_continued_fraction(a, x));
}

double regularized_gamma_q(double a, double x) {
  require(a > 0.0 && std::isfinite(a), "regularized_gamma_q: a must be positive and finite");
  require(x >= 0.0, "regularized_gamma_q: x must be non-negative");
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  if (x < a + 1.0) return std::max(0.0, 1.0 - gamma_p_series(a, x));
  return std::min(1.0, gamma_q_continued_fraction(a, x));
}

double chi_square_survival(double x, double dof) {
  require(dof > 0.0 && std::isfinite(dof), "chi_square_survival: dof must be positive and finite");
  require(!std::isnan(x), "chi_square_survival: x is NaN");
  if (x <= 0.0) return 1.0;
  return regularized_gamma_q(0.5 * dof, 0.5 * x);
}

double chi_square_cdf(double x, double dof) {
  require(dof > 0.0 && std::isfinite(dof), "chi_square_cdf: dof must be positive and finite");
  require(!std::isnan(x), "chi_square_cdf: x is NaN");
  if (x <= 0.0) return 0.0;
  return regularized_gamma_p(0.5 * dof, 0.5 * x);
}

double regularized_beta(double a, double b, double x) {
  require(a > 0.0 && b > 0.0 && std::isfinite(a) && std::isfinite(b),
          "regularized_beta: a and b must be positive and finite");
  require(x >= 0.0 && x <= 1.0, "regularized_beta: x must lie in [0, 1]");
  return incomplete_beta(a, b, x, 1.0 - x);
}

double student_t_cdf(double t, double dof) {
  require(dof > 0.0 && !std::isnan(dof), "student_t_cdf: dof must be positive");
  require(!std::isnan(t), "student_t_cdf: t is NaN");
  if (std::isinf(dof)) return normal_cdf(t);
  if (std::isinf(t)) return t > 0.0 ? 1.0 : 0.0;
  return t <= 0.0 ? student_t_lower_tail(t, dof) : 1.0 - student_t_lower_tail(-t, dof);
}

double student_t_quantile(double p, double dof) {
  require(dof > 0.0 && !std::isnan(dof), "student_t_quantile: dof must be positive");
  require(p >= 0.0 && p <= 1.0, "student_t_quantile: p must lie in [0, 1]");
  if (p == 0.0) return -std::numeric_limits<double>::infinity();
  if (p == 1.0) return std::numeric_limits<double>::infinity();
  if (std::isinf(dof)) return normal_quantile(p);
  if (p > 0.5) return -student_t_quantile(1.0 - p, dof);  // 1 − p exact for p ≥ ½
  if (p == 0.5) return 0.0;
  if (dof == 1.0) return std::tan(std::numbers::pi * (p - 0.5));  // Cauchy
  if (dof == 2.0) return (2.0 * p - 1.0) / std::sqrt(2.0 * p * (1.0 - p));
  // Start: Cornish–Fisher expansion about the normal quantile (A&S 26.7.5), clamped below 0.
  const double z = normal_quantile(p), z2 = z * z;
  double t =
      z + z * (z2 + 1.0) / (4.0 * dof) + z * ((5.0 * z2 + 16.0) * z2 + 3.0) / (96.0 * dof * dof);
  t = std::min(t, -1e-300);
  // Bracket [lo, hi] with F(lo) ≤ p ≤ F(hi), hi = 0 (F(0) = ½ ≥ p); widen lo geometrically.
  double hi = 0.0, lo = t;
  while (student_t_lower_tail(lo, dof) > p) {
    hi = lo;
    lo *= 2.0;
    if (std::isinf(lo)) return lo;
  }
  t = std::clamp(t, lo, hi);
  // Newton on F(t) − p, falling back to bisection whenever a step leaves the bracket.
  for (int k = 0; k < 200; ++k) {
    const double e = student_t_lower_tail(t, dof) - p;
    if (e == 0.0) break;
    if (e > 0.0)
      hi = t;
    else
      lo = t;
    double next = t - e / student_t_pdf(t, dof);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 4.0 * eps * std::abs(t)) {
      t = next;
      break;
    }
    t = next;
  }
  return t;
}

double binomial_upper_tail(std::uint64_t k, std::uint64_t n, double p) {
  require(p >= 0.0 && p <= 1.0, "binomial_upper_tail: p must lie in [0, 1]");
  if (k == 0) return 1.0;
  if (k > n) return 0.0;
  return incomplete_beta(static_cast<double>(k), static_cast<double>(n - k + 1), p, 1.0 - p);
}

double binomial_lower_tail(std::uint64_t k, std::uint64_t n, double p) {
  require(p >= 0.0 && p <= 1.0, "binomial_lower_tail: p must lie in [0, 1]");
  if (k >= n) return 1.0;
  // P(X ≤ k) = I_{1−p}(n − k, k + 1).
  return incomplete_beta(static_cast<double>(n - k), static_cast<double>(k + 1), 1.0 - p, p);
}

double sidak_alpha(double alpha, double tests) {
  require(alpha > 0.0 && alpha < 1.0, "sidak_alpha: alpha must lie in (0, 1)");
  require(tests >= 1.0 && std::isfinite(tests), "sidak_alpha: tests must be at least 1");
  return -std::expm1(std::log1p(-alpha) / tests);
}

}  // namespace ruleta::mc
