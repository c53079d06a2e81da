// Fresnel reflectance against known values: ((η−1)/(η+1))² at normal incidence, the
// unpolarised value ½((η²−1)/(η²+1))² at Brewster's angle (where the p-part vanishes), the
// trigonometric form of the Fresnel equations at oblique incidence, total internal
// reflection, reciprocity between the two sides; conductors against the normal-incidence
// formula ((n−1)² + k²)/((n+1)² + k²), the dielectric limit k = 0, and an independent
// real-arithmetic formula for oblique incidence. Deterministic tests.
#include "render/materials/fresnel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace ruleta::render {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Rs = sin²(θi−θt)/sin²(θi+θt), Rp = tan²(θi−θt)/tan²(θi+θt) (0 < θi, no TIR).
double fresnel_trigonometric(double theta_i, double eta) {
  const double theta_t = std::asin(std::sin(theta_i) / eta);
  const double rs = std::pow(std::sin(theta_i - theta_t) / std::sin(theta_i + theta_t), 2);
  const double rp = std::pow(std::tan(theta_i - theta_t) / std::tan(theta_i + theta_t), 2);
  return 0.5 * (rs + rp);
}

// Conductor reflectance in real arithmetic (the a², b² form of the Fresnel equations for a
// complex index n + ik, e.g. Born & Wolf §14.2): an implementation independent of std::complex.
double fresnel_conductor_real(double cos_i, double n, double k) {
  const double c2 = cos_i * cos_i, s2 = 1.0 - c2;
  const double t0 = n * n - k * k - s2;
  const double a2pb2 = std::sqrt(t0 * t0 + 4.0 * n * n * k * k);
  const double a = std::sqrt(0.5 * (a2pb2 + t0));
  const double t1 = a2pb2 + c2, t2 = 2.0 * cos_i * a;
  const double rs = (t1 - t2) / (t1 + t2);
  const double t3 = c2 * a2pb2 + s2 * s2, t4 = t2 * s2;
  const double rp = rs * (t3 - t4) / (t3 + t4);
  return 0.5 * (rs + rp);
}

TEST(FresnelDielectric, NormalIncidence) {
  for (double eta : {1.0, 1.33, 1.5, 2.42}) {
    const double r0 = std::pow((eta - 1.0) / (eta + 1.0), 2);
    EXPECT_NEAR(fresnel_dielectric(1.0, eta), r0, 1e-15);
    EXPECT_NEAR(fresnel_dielectric(-1.0, eta), r0, 1e-15);  // from inside: same
  }
  EXPECT_NEAR(fresnel_dielectric(1.0, 1.5), 0.04, 1e-15);
}

TEST(FresnelDielectric, BrewsterAngle) {
  for (double eta : {1.33, 1.5, 2.42}) {
    const double theta_b = std::atan(eta);
    const double expected = 0.5 * std::pow((eta * eta - 1.0) / (eta * eta + 1.0), 2);
    EXPECT_NEAR(fresnel_dielectric(std::cos(theta_b), eta), expected, 1e-14) << eta;
  }
  EXPECT_NEAR(fresnel_dielectric(std::cos(std::atan(1.5)), 1.5), 0.0739644970414201, 1e-13);
}

TEST(FresnelDielectric, ObliqueIncidenceBothSides) {
  for (double eta : {1.33, 1.5, 2.42}) {
    for (double deg : {5.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.0}) {
      EXPECT_NEAR(fresnel_dielectric(std::cos(deg * kDeg), eta),
                  fresnel_trigonometric(deg * kDeg, eta), 1e-13)
          << eta << " " << deg;
      // Inside, below the critical angle.
      const double theta = deg * kDeg * std::asin(1.0 / eta) / (90.0 * kDeg);
      EXPECT_NEAR(fresnel_dielectric(-std::cos(theta), eta),
                  fresnel_trigonometric(theta, 1.0 / eta), 1e-12)
          << eta << " inside " << theta;
    }
  }
  // A tabulated value: η = 1.5 at 45°, Rs = 0.0920134, Rp = 0.0084666.
  EXPECT_NEAR(fresnel_dielectric(std::cos(45.0 * kDeg), 1.5), 0.5 * (0.0920134 + 0.0084666), 1e-7);
}

TEST(FresnelDielectric, TotalInternalReflectionAndGrazing) {
  const double eta = 1.5, critical = std::asin(1.0 / eta);
  EXPECT_EQ(fresnel_dielectric(-std::cos(critical + 1e-6), eta), 1.0);
  EXPECT_EQ(fresnel_dielectric(-std::cos(60.0 * kDeg), eta), 1.0);
  EXPECT_LT(fresnel_dielectric(-std::cos(critical - 1e-3), eta), 1.0);
  EXPECT_EQ(fresnel_dielectric(0.0, eta), 1.0);
  EXPECT_NEAR(fresnel_dielectric(1e-9, eta), 1.0, 1e-8);
}

// The same interface seen from both sides: F(θi, η) = F(θt, 1/η) with Snell's θt.
TEST(FresnelDielectric, Reciprocity) {
  for (double deg = 1.0; deg < 90.0; deg += 7.0) {
    const double ti = deg * kDeg, tt = std::asin(std::sin(ti) / 1.5);
    EXPECT_NEAR(fresnel_dielectric(std::cos(ti), 1.5), fresnel_dielectric(-std::cos(tt), 1.5),
                1e-14)
        << deg;
  }
}

TEST(FresnelConductor, NormalIncidence) {
  const Rgb eta{0.200438, 0.924033, 1.102212}, k{3.912949, 2.452848, 2.142188};  // copper
  const Rgb F = fresnel_conductor(1.0, eta, k);
  for (int c = 0; c < 3; ++c) {
    const double n = eta[c], kk = k[c];
    EXPECT_NEAR(F[c], ((n - 1) * (n - 1) + kk * kk) / ((n + 1) * (n + 1) + kk * kk), 1e-14);
  }
  EXPECT_NEAR(F.r, 0.952141, 1e-6);  // copper is red: F.r > F.g > F.b
  EXPECT_GT(F.r, F.g);
  EXPECT_GT(F.g, F.b);
}

// ConductorFresnel (precomputed η², two-lane arithmetic, scaled amplitudes) gives
// fresnel_complex's value in every channel: metals, a channel with η > k, and k = 0 channels
// with η < 1, whose Re w changes sign at the critical angle (beyond it the fallback runs) —
// sampled at and just around that angle too.
TEST(FresnelConductor, PreparedFormEqualsTheComplexOne) {
  const std::vector<std::pair<Rgb, Rgb>> materials = {
      {{0.200438, 0.924033, 1.10221}, {3.91295, 2.45285, 2.14219}},  // copper
      {{0.143119, 0.374957, 1.44248}, {3.98316, 2.38572, 1.60322}},  // gold
      {{2.5, 1.1, 0.14}, {0.3, 2.1, 4.0}},
      {{0.8, 1.5, 0.5}, {0.0, 0.0, 0.0}}};
  for (const auto& [eta, k] : materials) {
    const ConductorFresnel F(eta, k);
    std::vector<double> cosines;
    for (int i = 0; i <= 400; ++i) cosines.push_back(i / 400.0);
    for (int c = 0; c < 3; ++c)  // the critical angles of k = 0 channels with η < 1
      if (k[c] == 0.0 && eta[c] < 1.0)
        for (double delta : {-1e-9, 0.0, 1e-9})
          cosines.push_back(std::sqrt((1.0 - eta[c]) * (1.0 + eta[c])) + delta);
    for (double cos_i : cosines) {
      const Rgb v = F(cos_i);
      for (int c = 0; c < 3; ++c) {
        const double ref = fresnel_complex(cos_i, {eta[c], k[c]});
        ASSERT_TRUE(std::isfinite(v[c])) << cos_i << " channel " << c;
        EXPECT_NEAR(v[c], ref, 1e-13)
            << cos_i << " channel " << c << " eta " << eta[c] << " k " << k[c];
      }
    }
  }
}

TEST(FresnelConductor, ObliqueIncidenceAndDielectricLimit) {
  for (double deg : {0.0, 10.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.5}) {
    const double c = std::cos(deg * kDeg);
    for (auto [n, k] :
         {std::pair{0.2, 3.9}, std::pair{1.1, 2.1}, std::pair{0.14, 4.0}, std::pair{2.5, 0.3}})
      EXPECT_NEAR(fresnel_complex(c, {n, k}), fresnel_conductor_real(c, n, k), 1e-12)
          << deg << " " << n << " " << k;
    EXPECT_NEAR(fresnel_complex(c, {1.5, 0.0}), fresnel_dielectric(c, 1.5), 1e-14) << deg;
  }
  // Sign of cosθ does not matter; grazing incidence reflects everything.
  const Rgb eta{0.2, 0.9, 1.1}, k{3.9, 2.4, 2.1};
  EXPECT_DOUBLE_EQ(fresnel_conductor(-0.3, eta, k).g, fresnel_conductor(0.3, eta, k).g);
  EXPECT_NEAR(fresnel_conductor(0.0, eta, k).b, 1.0, 1e-15);
}

}  // namespace
}  // namespace ruleta::render
