// Perlin noise and the noise textures (textures/noise.h, noise_textures.h): noise is 0 on the
// lattice, bounded by 1, of mean 0 over its period (z-test), Lipschitz-continuous (no jumps at
// cell faces) and periodic; fbm and turbulence of one octave are noise and |noise| (plus
// pbrt-v4's 0.2 ω for the octave beyond), and a footprint wider than the lattice leaves only
// their means; dots cover the expected area (binomial z-test); marble, windy and wrinkled stay
// in their ranges and are deterministic. Every z-test has |z| < 5 (false alarm < 6e-7).
#include "render/textures/noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mc/rng.h"
#include "render/textures/noise_textures.h"

namespace ruleta::render {
namespace {

constexpr double kZ = 5.0;

Vec3 random_point(mc::RandomStream& rng, double lo, double hi) {
  return {lo + (hi - lo) * rng.uniform(), lo + (hi - lo) * rng.uniform(),
          lo + (hi - lo) * rng.uniform()};
}

TEST(PerlinNoise, ZeroAtLatticePoints) {
  mc::RandomStream rng(1, 0);
  for (int i = 0; i < 10000; ++i) {
    const Vec3 p{std::floor(2000 * rng.uniform() - 1000), std::floor(2000 * rng.uniform() - 1000),
                 std::floor(2000 * rng.uniform() - 1000)};
    EXPECT_EQ(perlin_noise(p), 0.0) << p.x << " " << p.y << " " << p.z;
  }
}

// 3-D gradient noise is not bounded by 1: a multi-start local search finds maxima of |noise| up
// to 1.0358. |noise| < 1.04 at 10⁶ random points and after a local ascent from 2000 of them.
TEST(PerlinNoise, LiesWithinOnePointZeroFour) {
  constexpr double kBound = 1.04;
  mc::RandomStream rng(2, 0);
  double lo = 0.0, hi = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    const double n = perlin_noise(random_point(rng, -600.0, 600.0));
    lo = std::min(lo, n);
    hi = std::max(hi, n);
  }
  EXPECT_GE(lo, -kBound);
  EXPECT_LE(hi, kBound);
  EXPECT_LT(lo, -0.5);  // and it uses its range
  EXPECT_GT(hi, 0.5);
  double best = 0.0;
  for (int s = 0; s < 2000; ++s) {  // coordinate ascent of |noise|
    Vec3 p = random_point(rng, 0.0, 256.0);
    double b = std::abs(perlin_noise(p));
    for (double step = 0.05; step > 1e-9;) {
      bool moved = false;
      for (int d = 0; d < 6; ++d) {
        Vec3 q = p;
        (d < 2 ? q.x : d < 4 ? q.y : q.z) += d % 2 ? step : -step;
        if (const double v = std::abs(perlin_noise(q)); v > b) b = v, p = q, moved = true;
      }
      if (!moved) step *= 0.5;
    }
    best = std::max(best, b);
  }
  EXPECT_LT(best, kBound);
  EXPECT_GT(best, 0.99);
}

// The mean over a period is 0 (each gradient's contribution is odd about its lattice point).
TEST(PerlinNoise, MeanIsZeroOverAPeriod) {
  mc::RandomStream rng(3, 0);
  const int n = 400000;
  double s = 0.0, s2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = perlin_noise(random_point(rng, 0.0, 256.0));
    s += v;
    s2 += v * v;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_LT(std::abs(mean / std::sqrt(var / n)), kZ) << mean;
}

// |∂noise/∂x| ≤ max|w′| · 4 + 1 = 8.5 per axis (four differences of gradient values ≤ 4 apart,
// weights summing to 1), so |Δnoise| ≤ 15 |Δp|: small steps, also across cell faces, move it
// little.
TEST(PerlinNoise, IsLipschitzContinuous) {
  mc::RandomStream rng(4, 0);
  for (int i = 0; i < 200000; ++i) {
    Vec3 p = random_point(rng, -50.0, 50.0);
    if (i % 2) p.x = std::round(p.x) - 5e-5;  // straddle a cell face
    const Vec3 h = normalize(random_point(rng, -1.0, 1.0)) * 1e-4;
    EXPECT_LE(std::abs(perlin_noise(p + h) - perlin_noise(p)), 15.0 * 1e-4) << i;
  }
}

TEST(PerlinNoise, RepeatsEvery256) {
  mc::RandomStream rng(5, 0);
  for (int i = 0; i < 10000; ++i) {
    const Vec3 p = random_point(rng, -100.0, 100.0);
    EXPECT_NEAR(perlin_noise(p + Vec3{256, -512, 768}), perlin_noise(p), 1e-9);
  }
}

TEST(FractalNoise, OneOctaveIsNoise) {
  mc::RandomStream rng(6, 0);
  const Vec3 zero{};
  for (int i = 0; i < 10000; ++i) {
    const Vec3 p = random_point(rng, -20.0, 20.0);
    const double omega = rng.uniform();
    const double n = perlin_noise(p);
    EXPECT_EQ(fbm(p, zero, zero, omega, 1), n);
    EXPECT_NEAR(turbulence(p, zero, zero, omega, 1), std::abs(n) + 0.2 * omega, 1e-15);
    EXPECT_NEAR(
        fbm(p, zero, zero, omega, 3),
        n + omega * perlin_noise(p * 1.99) + omega * omega * perlin_noise(p * (1.99 * 1.99)),
        1e-14);
  }
}

// A footprint of |∂p/∂x| ≥ ½ allows no octave (n = 0): fbm is 0 and turbulence the mean
// 0.2 (1 + Σ_{i<octaves} ωⁱ) of the octaves it cannot resolve.
TEST(FractalNoise, WideFootprintLeavesTheMean) {
  const Vec3 wide{0.7, 0, 0}, zero{};
  EXPECT_EQ(fbm({1.3, 2.2, 0.4}, wide, zero, 0.5, 8), 0.0);
  double expected = 0.2;
  for (int i = 0; i < 8; ++i) expected += 0.2 * std::pow(0.5, i);
  EXPECT_NEAR(turbulence({1.3, 2.2, 0.4}, zero, wide, 0.5, 8), expected, 1e-15);
  // Between: n = −1 − log₂ 0.2 ≈ 1.32 octaves, a partial second one.
  const Vec3 mid{0.2, 0, 0}, p{1.3, 2.2, 0.4};
  const double s = smooth_step(-1.0 - std::log2(0.2) - 1.0, 0.3, 0.7);
  EXPECT_NEAR(fbm(p, mid, zero, 0.5, 8), perlin_noise(p) + 0.5 * s * perlin_noise(p * 1.99), 1e-14);
}

// The cells (i, j) ∈ [0, 40)² centred on integer points: a dot of radius 0.35 lies inside each
// cell whose noise is positive, so the inside fraction of uniform points is
// (cells with a dot)/1600 · π 0.35².
TEST(Dots, InsideFractionIsTheDotArea) {
  constexpr int K = 40;
  int with_dot = 0;
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) with_dot += perlin_noise(i + 0.5, j + 0.5) > 0.0;
  EXPECT_GT(with_dot, K * K / 4);
  EXPECT_LT(with_dot, 3 * K * K / 4);
  const double p = double(with_dot) / (K * K) * kPi * 0.35 * 0.35;
  mc::RandomStream rng(7, 0);
  const int n = 400000;
  int inside = 0;
  for (int k = 0; k < n; ++k) {
    const Vec2 st{-0.5 + K * rng.uniform(), -0.5 + K * rng.uniform()};
    const bool in = inside_polka_dot(st);
    inside += in;
    if (in) {  // only in cells with a dot, within 0.5 of the cell centre
      EXPECT_GT(perlin_noise(std::floor(st.x + 0.5) + 0.5, std::floor(st.y + 0.5) + 0.5), 0.0);
      EXPECT_LT(std::abs(st.x - std::floor(st.x + 0.5)), 0.5);
    }
  }
  const double f = double(inside) / n;
  EXPECT_LT(std::abs(f - p) / std::sqrt(p * (1 - p) / n), kZ) << f << " vs " << p;
}

TEST(Marble, ColourStaysInItsSplineRange) {
  for (int i = 0; i <= 6000; ++i) {
    const Rgb c = marble_colour(i / 6000.0);
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_GE(c[ch], 1.5 * 0.2 - 1e-12);
      EXPECT_LE(c[ch], 1.5 * 0.6 + 1e-12);
    }
  }
  EXPECT_NEAR(marble_colour(0.0).b, 0.9, 1e-12);
  EXPECT_NEAR(marble_colour(1.0).r, 0.87, 1e-12);
}

// Textures with pbrt-v4's defaults, evaluated at random points (zero footprint: every octave).
class NoiseTextures : public ::testing::Test {
 protected:
  template <class F>
  auto make(F TextureFactory::*kind, const TextureFactory& f) {
    const TextureContext ctx{params_, loc_, what_, diag_, inputs_, identity_, images_};
    return (f.*kind)(ctx);
  }
  io::ParamSet params_;
  io::SourceLocation loc_;
  std::string what_ = "texture 't'";
  io::Diagnostics diag_{[](const io::SourceLocation&, const std::string&) {}};
  TextureInputs inputs_{diag_};
  Transform identity_;
  ImageCache images_;
};

TEST_F(NoiseTextures, RangesAndDeterminism) {
  const auto fbm_t = make(&TextureFactory::make_float, fbm_texture_factory());
  const auto wrinkled = make(&TextureFactory::make_float, wrinkled_texture_factory());
  const auto windy = make(&TextureFactory::make_float, windy_texture_factory());
  const auto windy2 = make(&TextureFactory::make_float, windy_texture_factory());
  const auto marble = make(&TextureFactory::make_spectrum, marble_texture_factory());
  const auto dots = make(&TextureFactory::make_spectrum, dots_texture_factory());
  ASSERT_TRUE(fbm_t && wrinkled && windy && marble && dots);
  EXPECT_EQ(fbm_texture_factory().make_spectrum, nullptr);  // pbrt-v4's kinds
  EXPECT_EQ(marble_texture_factory().make_float, nullptr);
  // Bounds from |noise| < 1.04: 1.04 Σ_{i<8} 0.5ⁱ < 2.08 for fbm, 1.2 times that for turbulence,
  // and the product 1.04² (Σ_{i<3} 0.5ⁱ)(Σ_{i<6} 0.5ⁱ) < 4 of two fbm sums for windy.
  const double fbm_bound = 2.08, windy_bound = 4.0;
  mc::RandomStream rng(8, 0);
  double fbm_lo = 0, fbm_hi = 0, windy_hi = 0;
  for (int i = 0; i < 20000; ++i) {
    TextureEvalContext c;
    c.p = random_point(rng, -30.0, 30.0);
    c.uv = {rng.uniform() * 10, rng.uniform() * 10};
    const double f = fbm_t->evaluate(c), w = wrinkled->evaluate(c), y = windy->evaluate(c);
    EXPECT_LE(std::abs(f), fbm_bound);
    EXPECT_GE(w, 0.0);
    EXPECT_LE(w, 1.2 * fbm_bound);
    EXPECT_LE(std::abs(y), windy_bound);
    fbm_lo = std::min(fbm_lo, f);
    fbm_hi = std::max(fbm_hi, f);
    windy_hi = std::max(windy_hi, std::abs(y));
    EXPECT_EQ(y, windy2->evaluate(c));  // another instance: the same bits
    EXPECT_EQ(f, fbm_t->evaluate(c));
    const Rgb m = marble->evaluate(c);
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_GE(m[ch], 0.3 - 1e-12);
      EXPECT_LE(m[ch], 0.9 + 1e-12);
    }
    const Rgb d = dots->evaluate(c);
    EXPECT_TRUE(d.r == (inside_polka_dot(c.uv) ? 1.0 : 0.0));
  }
  EXPECT_LT(fbm_lo, -0.3);
  EXPECT_GT(fbm_hi, 0.3);
  EXPECT_GT(windy_hi, 0.0);
}

}  // namespace
}  // namespace ruleta::render
