// Test integrands on [0,1]^d with exact integrals: the six Genz (1984) families and two
// peaked integrands that defeat separable (VEGAS) grids. Header-only, for benchmarks and tests.
//
// Genz families (A. Genz, "Testing multidimensional integration routines", 1984), with
// difficulty vector a (aᵢ > 0) and shift u (uᵢ ∈ [0,1]):
//   oscillatory    f = cos(2π u₁ + Σ aᵢxᵢ)          I = Re[e^{2πi u₁} Πᵢ (e^{i aᵢ} − 1)/(i aᵢ)]
//   product peak   f = Πᵢ 1/(aᵢ⁻² + (xᵢ − uᵢ)²)     I = Πᵢ aᵢ [atan(aᵢ(1 − uᵢ)) + atan(aᵢuᵢ)]
//   corner peak    f = (1 + Σ aᵢxᵢ)^{−(d+1)}        I = 1/(d! Π aᵢ) Σ_{S⊆{1..d}} (−1)^{|S|}/(1 +
//   Σ_{i∈S} aᵢ) gaussian       f = exp(−Σ aᵢ²(xᵢ − uᵢ)²)         I = Πᵢ √π/(2aᵢ) [erf(aᵢ(1 − uᵢ)) +
//   erf(aᵢuᵢ)] continuous     f = exp(−Σ aᵢ|xᵢ − uᵢ|)           I = Πᵢ (2 − e^{−aᵢuᵢ} −
//   e^{−aᵢ(1−uᵢ)})/aᵢ discontinuous  f = exp(Σ aᵢxᵢ) if x₁ ≤ u₁ and x₂ ≤ u₂ (x₁ ≤ u₁ only when d =
//   1), else 0
//                                                    I = Πᵢ (e^{aᵢcᵢ} − 1)/aᵢ, cᵢ = uᵢ (i ≤ 2), 1
//                                                    otherwise
// Difficulty: the standard scaling of Genz's test package — a' ~ U(0,1)^d rescaled so that
// Σ aᵢ = h with h = 9.0, 7.25, 1.85, 7.03, 20.4, 4.3 for the six families in the order above;
// u ~ U(0,1)^d. Both are drawn from RandomStream(parameter_seed, family) so a (family, d, seed)
// triple always names the same integrand.
//
// Peaked integrands (width w = 0.1·√(d/2), so that at every d a peak holds a comparable share of
// the points a separable grid puts near it; each normalised so that its integral over R^d is 1):
//   diagonal  f = (1/K) Σ_k Πᵢ φ(xᵢ − c_k),  c_k = (k + ½)/K, K = 4: a ridge of Gaussians along
//             the diagonal; a separable grid sees K peaks per axis, i.e. K^d candidate cells.
//   corners   f = ½ Πᵢ φ(xᵢ − 0.2) + ½ Πᵢ φ(xᵢ − 0.8): two Gaussians in opposite corners (2^d
//   cells). with φ(t) = exp(−t²/w²)/(w√π);  I = (1/K) Σ_k Πᵢ ½[erf((1 − c_k)/w) + erf(c_k/w)].
#pragma once

#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mc/rng.h"

namespace ruleta::bench {

enum class TestFamily {
  oscillatory,
  product_peak,
  corner_peak,
  gaussian,
  continuous,
  discontinuous,
  diagonal,
  corners,
};

inline constexpr TestFamily genz_families[] = {TestFamily::oscillatory, TestFamily::product_peak,
                                               TestFamily::corner_peak, TestFamily::gaussian,
                                               TestFamily::continuous,  TestFamily::discontinuous};
inline constexpr TestFamily all_test_families[] = {
    TestFamily::oscillatory, TestFamily::product_peak, TestFamily::corner_peak,
    TestFamily::gaussian,    TestFamily::continuous,   TestFamily::discontinuous,
    TestFamily::diagonal,    TestFamily::corners};

inline const char* family_name(TestFamily f) {
  switch (f) {
    case TestFamily::oscillatory:
      return "oscillatory";
    case TestFamily::product_peak:
      return "product_peak";
    case TestFamily::corner_peak:
      return "corner_peak";
    case TestFamily::gaussian:
      return "gaussian";
    case TestFamily::continuous:
      return "continuous";
    case TestFamily::discontinuous:
      return "discontinuous";
    case TestFamily::diagonal:
      return "diagonal";
    case TestFamily::corners:
      return "corners";
  }
  return "?";
}

// Σ aᵢ of the Genz family (Genz's standard difficulty); 0 for the peaked integrands.
inline double genz_difficulty(TestFamily f) {
  switch (f) {
    case TestFamily::oscillatory:
      return 9.0;
    case TestFamily::product_peak:
      return 7.25;
    case TestFamily::corner_peak:
      return 1.85;
    case TestFamily::gaussian:
      return 7.03;
    case TestFamily::continuous:
      return 20.4;
    case TestFamily::discontinuous:
      return 4.3;
    default:
      return 0.0;
  }
}

// One test integrand on [0,1]^d: f(x) through operator(), its exact integral through exact().
class TestFunction {
 public:
  // Width w of the peaked integrands at dimension d.
  static double peak_width(std::size_t dim) {
    return 0.1 * std::sqrt(static_cast<double>(dim) / 2.0);
  }

  TestFunction(TestFamily family, std::size_t dim, std::uint64_t parameter_seed = 2026)
      : family_(family), dim_(dim), a_(dim), u_(dim) {
    if (dim == 0) throw std::invalid_argument("test function: dimension must be at least 1");
    mc::RandomStream rng(parameter_seed, static_cast<std::uint64_t>(family));
    double sum = 0.0;
    for (std::size_t i = 0; i < dim; ++i) {
      a_[i] = rng.uniform53() + 1e-3;  // strictly positive
      sum += a_[i];
    }
    for (std::size_t i = 0; i < dim; ++i) {
      a_[i] *= genz_difficulty(family) / sum;
      u_[i] = rng.uniform53();
    }
    if (family == TestFamily::diagonal) {
      for (int k = 0; k < diagonal_peaks; ++k) centres_.push_back((k + 0.5) / diagonal_peaks);
    } else if (family == TestFamily::corners) {
      centres_ = {0.2, 0.8};
    }
    const double w = peak_width(dim);
    inv_w2_ = 1.0 / (w * w);
    norm_ = std::pow(w * std::sqrt(std::numbers::pi), -static_cast<double>(dim)) /
            static_cast<double>(std::max<std::size_t>(centres_.size(), 1));
  }

  TestFamily family() const { return family_; }
  std::size_t dim() const { return dim_; }
  std::string name() const { return family_name(family_); }
  const std::vector<double>& a() const { return a_; }
  const std::vector<double>& u() const { return u_; }

  double operator()(std::span<const double> x) const {
    const std::size_t d = dim_;
    switch (family_) {
      case TestFamily::oscillatory: {
        double s = 2.0 * std::numbers::pi * u_[0];
        for (std::size_t i = 0; i < d; ++i) s += a_[i] * x[i];
        return std::cos(s);
      }
      case TestFamily::product_peak: {
        double p = 1.0;
        for (std::size_t i = 0; i < d; ++i) {
          const double t = x[i] - u_[i];
          p *= 1.0 / (1.0 / (a_[i] * a_[i]) + t * t);
        }
        return p;
      }
      case TestFamily::corner_peak: {
        double s = 1.0;
        for (std::size_t i = 0; i < d; ++i) s += a_[i] * x[i];
        return std::pow(s, -static_cast<double>(d + 1));
      }
      case TestFamily::gaussian: {
        double s = 0.0;
        for (std::size_t i = 0; i < d; ++i) {
          const double t = a_[i] * (x[i] - u_[i]);
          s += t * t;
        }
        return std::exp(-s);
      }
      case TestFamily::continuous: {
        double s = 0.0;
        for (std::size_t i = 0; i < d; ++i) s += a_[i] * std::abs(x[i] - u_[i]);
        return std::exp(-s);
      }
      case TestFamily::discontinuous: {
        if (x[0] > u_[0] || (d > 1 && x[1] > u_[1])) return 0.0;
        double s = 0.0;
        for (std::size_t i = 0; i < d; ++i) s += a_[i] * x[i];
        return std::exp(s);
      }
      case TestFamily::diagonal:
      case TestFamily::corners: {
        const double inv_w2 = inv_w2_;
        double total = 0.0;
        for (double c : centres_) {
          double s = 0.0;
          for (std::size_t i = 0; i < d; ++i) s += (x[i] - c) * (x[i] - c);
          total += std::exp(-s * inv_w2);
        }
        return norm_ * total;
      }
    }
    return 0.0;
  }

  // The exact integral over [0,1]^d (closed forms at the top of this file).
  double exact() const {
    const std::size_t d = dim_;
    switch (family_) {
      case TestFamily::oscillatory: {
        std::complex<double> p = std::polar(1.0, 2.0 * std::numbers::pi * u_[0]);
        const std::complex<double> i1(0.0, 1.0);
        for (std::size_t i = 0; i < d; ++i) p *= (std::exp(i1 * a_[i]) - 1.0) / (i1 * a_[i]);
        return p.real();
      }
      case TestFamily::product_peak: {
        double p = 1.0;
        for (std::size_t i = 0; i < d; ++i)
          p *= a_[i] * (std::atan(a_[i] * (1.0 - u_[i])) + std::atan(a_[i] * u_[i]));
        return p;
      }
      case TestFamily::corner_peak: {
        // Inclusion–exclusion over the 2^d vertices, in long double against cancellation.
        if (d > 30) throw std::invalid_argument("corner peak: exact integral needs d <= 30");
        long double sum = 0.0L, prod = 1.0L;
        for (std::size_t i = 0; i < d; ++i) prod *= static_cast<long double>(a_[i]) * (i + 1);
        for (std::uint64_t s = 0; s < (std::uint64_t{1} << d); ++s) {
          long double t = 1.0L;
          int bits = 0;
          for (std::size_t i = 0; i < d; ++i)
            if (s >> i & 1) t += a_[i], ++bits;
          sum += (bits % 2 ? -1.0L : 1.0L) / t;
        }
        return static_cast<double>(sum / prod);
      }
      case TestFamily::gaussian: {
        double p = 1.0;
        for (std::size_t i = 0; i < d; ++i)
          p *= std::sqrt(std::numbers::pi) / (2.0 * a_[i]) *
               (std::erf(a_[i] * (1.0 - u_[i])) + std::erf(a_[i] * u_[i]));
        return p;
      }
      case TestFamily::continuous: {
        double p = 1.0;
        for (std::size_t i = 0; i < d; ++i)
          p *= (2.0 - std::exp(-a_[i] * u_[i]) - std::exp(-a_[i] * (1.0 - u_[i]))) / a_[i];
        return p;
      }
      case TestFamily::discontinuous: {
        double p = 1.0;
        for (std::size_t i = 0; i < d; ++i) {
          const double c = i < 2 ? u_[i] : 1.0;
          p *= std::expm1(a_[i] * c) / a_[i];
        }
        return p;
      }
      case TestFamily::diagonal:
      case TestFamily::corners: {
        double total = 0.0;
        for (double c : centres_) {
          const double w = peak_width(d);
          const double one = 0.5 * (std::erf((1.0 - c) / w) + std::erf(c / w));
          total += std::pow(one, static_cast<double>(d));
        }
        return total / static_cast<double>(centres_.size());
      }
    }
    return 0.0;
  }

 private:
  static constexpr int diagonal_peaks = 4;
  TestFamily family_;
  std::size_t dim_;
  std::vector<double> a_, u_, centres_;
  double norm_ = 1.0, inv_w2_ = 1.0;
};

// A compiled Genz integrand: one concrete functor type per family, its constants precomputed
// (the phase 2πu₁, aᵢ⁻², the exponent d + 1), stored inline (no std::vector indirection), and
// no dispatch per call. Same parameters as TestFunction(family, d, seed) and mathematically the
// same f; `exact()` is the TestFunction's. This is what the benchmarks evaluate, for the floor,
// for every estimator and, through gsl_callback below, for GSL.
//   oscillatory   cos(φ + Σ aᵢxᵢ),  φ = 2πu₁
//   product peak  1 / Πᵢ (aᵢ⁻² + (xᵢ − uᵢ)²)          (one division instead of d)
//   corner peak   1 / s^(d+1),  s = 1 + Σ aᵢxᵢ      (integer power by squaring, no pow)
//   gaussian      exp(−Σ (aᵢ(xᵢ − uᵢ))²)
//   continuous    exp(−Σ aᵢ|xᵢ − uᵢ|)
//   discontinuous exp(Σ aᵢxᵢ) if x₁ ≤ u₁ (and x₂ ≤ u₂ when d > 1), else 0
template <TestFamily Family>
class GenzIntegrand {
 public:
  static constexpr std::size_t max_dim = 16;

  explicit GenzIntegrand(const TestFunction& f) : dim_(f.dim()), exact_(f.exact()) {
    static_assert(Family != TestFamily::diagonal && Family != TestFamily::corners,
                  "GenzIntegrand covers the six Genz families");
    if (f.family() != Family) throw std::invalid_argument("GenzIntegrand: family mismatch");
    if (dim_ > max_dim) throw std::invalid_argument("GenzIntegrand: at most 16 dimensions");
    for (std::size_t i = 0; i < dim_; ++i) {
      a_[i] = f.a()[i];
      u_[i] = f.u()[i];
      c_[i] = 1.0 / (a_[i] * a_[i]);
    }
    phase_ = 2.0 * std::numbers::pi * u_[0];
  }

  std::size_t dim() const { return dim_; }
  double exact() const { return exact_; }
  // The precomputed constants (genz_batched.h evaluates the same f from them).
  const double* a() const { return a_; }
  const double* u() const { return u_; }
  const double* inverse_a2() const { return c_; }  // aᵢ⁻²
  double phase() const { return phase_; }

  double operator()(std::span<const double> x) const {
    const std::size_t d = dim_;
    if constexpr (Family == TestFamily::oscillatory) {
      double s = phase_;
      for (std::size_t i = 0; i < d; ++i) s += a_[i] * x[i];
      return std::cos(s);
    } else if constexpr (Family == TestFamily::product_peak) {
      double p = 1.0;
      for (std::size_t i = 0; i < d; ++i) {
        const double t = x[i] - u_[i];
        p *= c_[i] + t * t;
      }
      return 1.0 / p;
    } else if constexpr (Family == TestFamily::corner_peak) {
      double s = 1.0;
      for (std::size_t i = 0; i < d; ++i) s += a_[i] * x[i];
      double p = 1.0;  // s^(d+1) by squaring
      for (std::size_t e = d + 1;;) {
        if (e & 1) p *= s;
        e >>= 1;
        if (e == 0) break;
        s *= s;
      }
      return 1.0 / p;
    } else if constexpr (Family == TestFamily::gaussian) {
      double s = 0.0;
      for (std::size_t i = 0; i < d; ++i) {
        const double t = a_[i] * (x[i] - u_[i]);
        s += t * t;
      }
      return std::exp(-s);
    } else if constexpr (Family == TestFamily::continuous) {
      double s = 0.0;
      for (std::size_t i = 0; i < d; ++i) s += a_[i] * std::abs(x[i] - u_[i]);
      return std::exp(-s);
    } else {
      if (x[0] > u_[0] || (d > 1 && x[1] > u_[1])) return 0.0;
      double s = 0.0;
      for (std::size_t i = 0; i < d; ++i) s += a_[i] * x[i];
      return std::exp(s);
    }
  }

 private:
  std::size_t dim_;
  double exact_;
  double phase_ = 0.0;
  double a_[max_dim] = {}, u_[max_dim] = {}, c_[max_dim] = {};
};

// The best C callback GSL's gsl_monte_function can take for a compiled integrand F: params is
// the F itself, and F::operator() inlines into this one function (one indirect call per point,
// which GSL's interface imposes).
template <class F>
double gsl_callback(double* x, std::size_t dim, void* params) {
  return (*static_cast<const F*>(params))(std::span<const double>(x, dim));
}

// Calls fn(Form<family>(f)) with the family fixed at compile time; Form is GenzIntegrand (the
// point form) or GenzBatch (genz_batched.h).
template <template <TestFamily> class Form, class Fn>
decltype(auto) with_genz_form(const TestFunction& f, Fn&& fn) {
  switch (f.family()) {
    case TestFamily::oscillatory:
      return fn(Form<TestFamily::oscillatory>(f));
    case TestFamily::product_peak:
      return fn(Form<TestFamily::product_peak>(f));
    case TestFamily::corner_peak:
      return fn(Form<TestFamily::corner_peak>(f));
    case TestFamily::gaussian:
      return fn(Form<TestFamily::gaussian>(f));
    case TestFamily::continuous:
      return fn(Form<TestFamily::continuous>(f));
    case TestFamily::discontinuous:
      return fn(Form<TestFamily::discontinuous>(f));
    default:
      throw std::invalid_argument("with_genz_form: not a Genz family");
  }
}

template <class Fn>
decltype(auto) with_genz_integrand(const TestFunction& f, Fn&& fn) {
  return with_genz_form<GenzIntegrand>(f, std::forward<Fn>(fn));
}

}  // namespace ruleta::bench
