// The Genz integrands in the batched form (src/mc/integrand.h): a block of points in, a block
// of values out, written so that g++ vectorises the block — the transcendental functions are
// mc::vmath's (glibc's libmvec inside the loop: ≈ 0.7 ns per cos or exp against 9.5 and 3.9 ns
// for the scalar calls here), and the loop is compiled for AVX-512, AVX2 and baseline x86-64,
// the best picked at load time (mc/vector_clones.h). Mathematically the same f as
// GenzIntegrand<family> (genz.h), from its constants; the sums are formed in the same order,
// so values differ from the point form only by libmvec's rounding (≤ 4 ulp). This is what a
// user with a vectorisable integrand gets from Ruleta's batched interface — and what GSL's
// one-point gsl_monte_function callback cannot express.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>

#include "genz.h"
#include "mc/vector_clones.h"
#include "mc/vector_math.h"

namespace ruleta::bench {

template <TestFamily Family>
class GenzBatch {
 public:
  explicit GenzBatch(const TestFunction& f) : g_(f) {}

  std::size_t dim() const { return g_.dim(); }
  double exact() const { return g_.exact(); }
  const GenzIntegrand<Family>& point_form() const { return g_; }

  // values[i] = f(point i), points row-major in xs. Two passes over the block: the argument of
  // the transcendental function (d multiply-adds per point), then the function, vectorised.
  // The dimension is a compile-time constant for d ≤ 8 (as it is in most users' integrands):
  // with d a variable, the short inner loop's overhead was half the cost at d = 2.
  RULETA_VECTOR_CLONES
  void operator()(std::span<const double> xs, std::span<double> values) const {
    switch (g_.dim()) {
      case 1:
        return evaluate<1>(xs, values);
      case 2:
        return evaluate<2>(xs, values);
      case 3:
        return evaluate<3>(xs, values);
      case 4:
        return evaluate<4>(xs, values);
      case 5:
        return evaluate<5>(xs, values);
      case 6:
        return evaluate<6>(xs, values);
      case 7:
        return evaluate<7>(xs, values);
      case 8:
        return evaluate<8>(xs, values);
      default:
        return evaluate<0>(xs, values);
    }
  }

 private:
  // The block for dimension D (0: g_.dim() at run time). Inlined into the cloned operator(), so
  // it is compiled for each clone's instruction set.
  template <std::size_t D>
  [[gnu::always_inline]] inline void evaluate(std::span<const double> xs,
                                              std::span<double> values) const {
    const std::size_t n = values.size(), d = D != 0 ? D : g_.dim();
    const double* x = xs.data();
    const double* a = g_.a();
    const double* u = g_.u();
    double* out = values.data();
    if constexpr (Family == TestFamily::oscillatory) {  // cos(φ + Σ aᵢxᵢ)
      for (std::size_t i = 0; i < n; ++i) {
        double s = g_.phase();
        for (std::size_t k = 0; k < d; ++k) s += a[k] * x[i * d + k];
        out[i] = s;
      }
      for (std::size_t i = 0; i < n; ++i) out[i] = mc::vmath::cos(out[i]);
    } else if constexpr (Family == TestFamily::product_peak) {  // 1 / Πᵢ (aᵢ⁻² + (xᵢ − uᵢ)²)
      const double* c = g_.inverse_a2();
      for (std::size_t i = 0; i < n; ++i) {
        double p = 1.0;
        for (std::size_t k = 0; k < d; ++k) {
          const double t = x[i * d + k] - u[k];
          p *= c[k] + t * t;
        }
        out[i] = 1.0 / p;
      }
    } else if constexpr (Family == TestFamily::corner_peak) {  // the point form's loop
      for (std::size_t i = 0; i < n; ++i) out[i] = g_(xs.subspan(i * d, d));
    } else if constexpr (Family == TestFamily::gaussian) {  // exp(−Σ (aᵢ(xᵢ − uᵢ))²)
      for (std::size_t i = 0; i < n; ++i) {
        double s = 0.0;
        for (std::size_t k = 0; k < d; ++k) {
          const double t = a[k] * (x[i * d + k] - u[k]);
          s += t * t;
        }
        out[i] = -s;
      }
      for (std::size_t i = 0; i < n; ++i) out[i] = mc::vmath::exp(out[i]);
    } else if constexpr (Family == TestFamily::continuous) {  // exp(−Σ aᵢ|xᵢ − uᵢ|)
      for (std::size_t i = 0; i < n; ++i) {
        double s = 0.0;
        for (std::size_t k = 0; k < d; ++k) s += a[k] * std::abs(x[i * d + k] - u[k]);
        out[i] = -s;
      }
      for (std::size_t i = 0; i < n; ++i) out[i] = mc::vmath::exp(out[i]);
    } else {  // exp(Σ aᵢxᵢ) if x₁ ≤ u₁ (and x₂ ≤ u₂), else 0: exp of every point times the mask
      // — without branches (at d = 4, 62 % of the points are inside: a branch per point is
      // mispredicted often, and costs more than the exp); outside points take exp(0) (an
      // argument of −∞ or −1000 would send their lanes down libmvec's scalar special-case path).
      // In pieces of 64 points, the masks on the stack. (At d = 2 only 7 % are inside, and the
      // point form, which skips their exp, is faster.)
      const double u1 = d > 1 ? u[1] : 1.0;  // x ≤ 1 always: no second condition when d = 1
      constexpr std::size_t piece = 64;
      double mask[piece];
      for (std::size_t i0 = 0; i0 < n; i0 += piece) {
        const std::size_t m = std::min(piece, n - i0);
        for (std::size_t i = 0; i < m; ++i) {
          const double* p = x + (i0 + i) * d;
          double s = 0.0;
          for (std::size_t k = 0; k < d; ++k) s += a[k] * p[k];
          mask[i] = inside(p, u[0], u1, d);
          out[i0 + i] = s * mask[i];
        }
        for (std::size_t i = 0; i < m; ++i) out[i0 + i] = mc::vmath::exp(out[i0 + i]) * mask[i];
      }
    }
  }

  // 1 if the point p is in the discontinuous family's box x₁ ≤ u₁, x₂ ≤ u₂, else 0 — as a
  // number, so that no branch is taken.
  static double inside(const double* p, double u0, double u1, std::size_t d) {
    const double p1 = d > 1 ? p[1] : 0.0;
    return static_cast<double>(static_cast<int>(p[0] <= u0) & static_cast<int>(p1 <= u1));
  }
  GenzIntegrand<Family> g_;
};

// Calls fn(GenzBatch<family>(f)) with the family fixed at compile time.
template <class Fn>
decltype(auto) with_genz_batch(const TestFunction& f, Fn&& fn) {
  return with_genz_form<GenzBatch>(f, std::forward<Fn>(fn));
}

}  // namespace ruleta::bench
