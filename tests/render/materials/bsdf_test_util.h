// Shared helpers of the BSDF tests: directions from angles, a sphere domain focused on a lobe
// (for the chi-square harness), and the generic checks every BSDF gets — sample() against
// pdf_solid_angle() by chi-square, the sample weight against f·|cosθi|/pdf, and the
// directional albedo ∫ f |cosθi| dωi estimated with its standard error.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "mc/accumulator.h"
#include "mc/rng.h"
#include "mc/warps.h"
#include "render/bsdf.h"
#include "render/geometry.h"
#include "support/chi_square.h"

namespace ruleta::render::testing {

inline double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// The unit direction with polar angle θ (from +z) and azimuth φ.
inline Vec3 spherical(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

inline const char* mode_name(TransportMode m) {
  return m == TransportMode::radiance ? "radiance" : "importance";
}

// All unit directions in solid-angle measure, in coordinates about a centre direction c
// (a lobe's peak): cells are cut in (s, φ') with 1 − cosθ' = 2 s^k, s ∈ [0, 1], φ' the azimuth
// about c. dω = d(cosθ') dφ' = 2k s^(k−1) ds dφ'. k = 1 is the plain sphere rotated to c;
// larger k crowds the cells near c so narrow lobes span many of them.
struct LobeDomain {
  using Point = Vec3;
  Frame frame;
  double k = 1.0;
  std::size_t ns = 24, nphi = 48;
  LobeDomain(Vec3 centre, double k_, std::size_t ns_ = 24, std::size_t nphi_ = 48)
      : frame(Frame::from_normal(normalize(centre))), k(k_), ns(ns_), nphi(nphi_) {}
  test::Grid grid() const { return {{0.0, -std::numbers::pi}, {1.0, std::numbers::pi}, ns, nphi}; }
  std::optional<Vec2> parameter(Vec3 w) const {
    if (!(std::abs(length(w) - 1.0) <= 1e-9)) return std::nullopt;
    const Vec3 l = frame.to_local(w);
    // 1 − cosθ' without cancellation near the pole: sin²θ'/(1 + cosθ') for cosθ' > 0.
    const double s2 = l.x * l.x + l.y * l.y;
    const double one_minus_cos = l.z > 0.0 ? s2 / (1.0 + l.z) : 1.0 - l.z;
    const double s = std::pow(std::clamp(0.5 * one_minus_cos, 0.0, 1.0), 1.0 / k);
    return Vec2{s, std::atan2(l.y, l.x)};
  }
  Vec3 point(Vec2 p) const {
    const double one_minus_cos = 2.0 * std::pow(p.x, k);
    const double z = 1.0 - one_minus_cos;
    const double r = std::sqrt(std::max(0.0, one_minus_cos * (2.0 - one_minus_cos)));
    return frame.to_world({r * std::cos(p.y), r * std::sin(p.y), z});
  }
  double jacobian(Vec2 p) const { return 2.0 * k * std::pow(p.x, k - 1.0); }
  std::string name() const { return "lobe"; }
};

// A crowding exponent for lobes of width ~α: the second ring of cells ends near θ' ≈ α.
inline double lobe_exponent(double alpha) {
  const double k = 2.0 * std::log(alpha / 2.0) / std::log(2.0 / 24.0);
  return std::clamp(k, 1.0, 6.0);
}

// The domain for a lobe of width ~α around `peak`: crowded around the peak for narrow lobes;
// for α ≥ 0.3 the plain sphere about the pole on the peak's side, whose equator (the horizon,
// where reflection lobes are cut off) is then a grid line.
inline LobeDomain lobe_domain(Vec3 peak, double alpha) {
  if (alpha >= 0.3) return LobeDomain({0.0, 0.0, peak.z >= 0.0 ? 1.0 : -1.0}, 1.0);
  return LobeDomain(peak, lobe_exponent(alpha));
}

inline std::string describe(const char* what, Vec3 wo, TransportMode mode) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s wo=(%.4f, %.4f, %.4f) mode=%s", what, wo.x, wo.y, wo.z,
                mode_name(mode));
  return buf;
}

// Which directions a chi-square run looks at: all, only reflections (wi on wo's side) or only
// refractions. Restricting to one side lets a focused domain resolve one lobe without the other
// lobe being a narrow spike inside a coarse cell (which no quadrature integrates reliably).
enum class Side { both, reflection, transmission };
inline bool on_side(Side side, Vec3 wo, Vec3 wi) {
  if (side == Side::both) return true;
  return (side == Side::reflection) == (wo.z * wi.z > 0.0);
}

// sample() against pdf_solid_angle() on `domain`. Specular samples, failed samples and samples
// on the excluded side are the discrete part (their mass is 1 − ∫ pdf over the side kept).
// False-alarm rate: opt.alpha (1e−6) per call, divided among opt.subtests.
template <class Domain>
test::ChiSquareResult chi_square_bsdf(const Bsdf& bsdf, Vec3 wo, TransportMode mode,
                                      const Domain& domain, test::ChiSquareOptions opt = {},
                                      Side side = Side::both) {
  opt.discrete_part = true;
  auto sample = [&](mc::RandomStream& rng) -> std::optional<Vec3> {
    const double ul = rng.uniform();
    const double u0 = rng.uniform(), u1 = rng.uniform();
    const std::optional<BsdfSample> s = bsdf.sample(wo, ul, {u0, u1}, mode);
    if (!s || s->specular || !on_side(side, wo, s->wi)) return std::nullopt;
    return s->wi;
  };
  auto pdf = [&](Vec3 wi) {
    return on_side(side, wo, wi) ? bsdf.pdf_solid_angle(wo, wi, mode) : 0.0;
  };
  return test::chi_square_test(domain, sample, pdf, opt, describe("bsdf", wo, mode));
}

// For n samples: pdf_solid_angle(wo, wi) equals the sample's pdf, and the weight equals
// f(wo, wi)|cosθi|/pdf (relative tolerance `tol`, rounding of the reconstructed half vector);
// weights are finite and ≥ 0, wi is a unit vector and `transmission` says which side it is on.
inline void expect_consistent_samples(const Bsdf& bsdf, Vec3 wo, TransportMode mode, int n = 20000,
                                      double tol = 1e-6) {
  mc::RandomStream rng(7, 0);
  int bad = 0, checked = 0;
  for (int i = 0; i < n && bad < 5; ++i) {
    const double ul = rng.uniform(), u0 = rng.uniform(), u1 = rng.uniform();
    const std::optional<BsdfSample> s = bsdf.sample(wo, ul, {u0, u1}, mode);
    if (!s) continue;
    ++checked;
    const BsdfSample& b = *s;
    bool ok = std::abs(length(b.wi) - 1.0) < 1e-9 && b.weight.is_finite() && b.weight.r >= 0 &&
              b.weight.g >= 0 && b.weight.b >= 0 && b.pdf_solid_angle > 0.0 &&
              b.transmission == (b.wi.z * wo.z < 0.0);
    if (!b.specular) {
      const double p = bsdf.pdf_solid_angle(wo, b.wi, mode);
      const Rgb f = bsdf.f(wo, b.wi, mode);
      ok = ok && std::abs(p - b.pdf_solid_angle) <= tol * b.pdf_solid_angle;
      for (int c = 0; c < 3; ++c) {
        const double expected = f[c] * abs_cos_theta(b.wi) / p;
        ok = ok &&
             std::abs(expected - b.weight[c]) <= tol * std::max(expected, b.weight[c]) + 1e-300;
      }
      if (!ok)
        ADD_FAILURE() << describe("sample", wo, mode) << " wi=(" << b.wi.x << ", " << b.wi.y << ", "
                      << b.wi.z << ") pdf " << b.pdf_solid_angle << " vs pdf_solid_angle " << p
                      << "; weight.g " << b.weight.g << " vs f|cos|/pdf "
                      << f.g * abs_cos_theta(b.wi) / p;
    } else {
      ok = ok && bsdf.pdf_solid_angle(wo, b.wi, mode) == 0.0 && bsdf.f(wo, b.wi, mode).is_black();
      if (!ok) ADD_FAILURE() << describe("specular sample", wo, mode);
    }
    if (!ok) ++bad;
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(checked, 0) << describe("no sample at all", wo, mode);
}

// Directional albedo per channel, ∫ f(wo, wi)|cosθi| dωi, estimated by the BSDF's own
// sampling: the mean of the weights (failed samples count 0).
struct Albedo {
  mc::Accumulator c[3];
};
inline Albedo albedo_by_sampling(const Bsdf& bsdf, Vec3 wo, TransportMode mode, std::uint64_t n,
                                 std::uint64_t seed = 11) {
  Albedo a;
  mc::RandomStream rng(seed, 0);
  for (std::uint64_t i = 0; i < n; ++i) {
    const double ul = rng.uniform(), u0 = rng.uniform(), u1 = rng.uniform();
    const std::optional<BsdfSample> s = bsdf.sample(wo, ul, {u0, u1}, mode);
    const Rgb w = s ? s->weight : Rgb{};
    for (int c = 0; c < 3; ++c) a.c[c].add(w[c]);
  }
  return a;
}
// The same integral by uniform sphere sampling of f|cosθi| (independent of sample()).
inline Albedo albedo_by_uniform_sphere(const Bsdf& bsdf, Vec3 wo, TransportMode mode,
                                       std::uint64_t n, std::uint64_t seed = 13) {
  Albedo a;
  mc::RandomStream rng(seed, 0);
  for (std::uint64_t i = 0; i < n; ++i) {
    const double u0 = rng.uniform(), u1 = rng.uniform();
    const Vec3 wi = mc::square_to_uniform_sphere({u0, u1});
    const Rgb v = bsdf.f(wo, wi, mode) * (abs_cos_theta(wi) * 4.0 * std::numbers::pi);
    for (int c = 0; c < 3; ++c) a.c[c].add(v[c]);
  }
  return a;
}

// Energy bound: each channel's albedo ≤ 1 + 5σ (one-sided 5σ: 2.9e−7 per channel, < 1e−6 for
// the three together).
inline void expect_albedo_at_most_one(const Albedo& a, const std::string& what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_LE(a.c[c].mean(), 1.0 + 5.0 * a.c[c].standard_error() + 1e-12)
        << what << " channel " << c << " albedo " << a.c[c].mean() << " ± "
        << a.c[c].standard_error();
}

// Two independent estimates of the same albedo agree: |a − b| ≤ 5 √(σa² + σb²) on the channel
// mean (two-sided 5σ: 5.7e−7).
inline void expect_same_albedo(const Albedo& a, const Albedo& b, const std::string& what) {
  double ma = 0, mb = 0, va = 0, vb = 0;
  for (int c = 0; c < 3; ++c) {
    ma += a.c[c].mean() / 3.0;
    mb += b.c[c].mean() / 3.0;
  }
  // Channels are strongly correlated; bound the variance of the channel mean by the largest.
  for (int c = 0; c < 3; ++c) {
    va = std::max(va, a.c[c].standard_error() * a.c[c].standard_error());
    vb = std::max(vb, b.c[c].standard_error() * b.c[c].standard_error());
  }
  EXPECT_LE(std::abs(ma - mb), 5.0 * std::sqrt(va + vb))
      << what << ": sampled albedo " << ma << " vs uniform-sphere albedo " << mb;
}

}  // namespace ruleta::render::testing
