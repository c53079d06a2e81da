// The film's sensor (sensor.h): the chromaticity formulas against tabulated CIE values, the sRGB
// matrices, the Bradford white balance (a temperature's own white becomes (1, 1, 1), D65 is
// nearly the identity) and the imaging ratio.
#include <gtest/gtest.h>

#include <cmath>

#include "render/sensor.h"

namespace ruleta::render {
namespace {

double max_off_identity(const Mat3& m) {
  double worst = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(m.m[i][j] - (i == j ? 1.0 : 0.0)));
  return worst;
}

// Tabulated (CIE 15:2004; Wyszecki & Stiles): D65 at 6504 K, D50 at 5003 K, D75 at 7504 K; the
// Planckian locus at 2000, 3000 and 5000 K. The formulas are fits: 3e-4 bounds the daylight
// locus's error here, 5e-4 Kim et al.'s (3.7e-4 in x at 3000 K).
TEST(Sensor, ChromaticitiesFollowTheCieTables) {
  struct Point {
    double kelvin, x, y;
  };
  for (const Point& p : {Point{6504, 0.31271, 0.32902}, Point{5003, 0.34567, 0.35850},
                         Point{7504, 0.29902, 0.31485}}) {
    const Chromaticity c = daylight_chromaticity(p.kelvin);
    EXPECT_NEAR(c.x, p.x, 3e-4) << p.kelvin;
    EXPECT_NEAR(c.y, p.y, 3e-4) << p.kelvin;
  }
  for (const Point& p : {Point{2000, 0.52669, 0.41331}, Point{3000, 0.43695, 0.40410},
                         Point{5000, 0.34510, 0.35162}}) {
    const Chromaticity c = planckian_chromaticity(p.kelvin);
    EXPECT_NEAR(c.x, p.x, 5e-4) << p.kelvin;
    EXPECT_NEAR(c.y, p.y, 5e-4) << p.kelvin;
  }
  // pbrt-v4's white-balance illuminant: daylight of T·1.4388/1.4380 from 4000 K, a blackbody
  // below; 6500 K is D65.
  const Chromaticity d65 = white_balance_illuminant(6500), a = white_balance_illuminant(3000);
  EXPECT_NEAR(d65.x, 0.31271, 3e-4);
  EXPECT_NEAR(d65.y, 0.32902, 3e-4);
  EXPECT_EQ(a.x, planckian_chromaticity(3000 * 1.4388 / 1.4380).x);
}

TEST(Sensor, SrgbMatricesHaveTheirWhiteAndLuminance) {
  const Mat3& m = xyz_from_linear_srgb();
  const Vec3 white = m * Vec3{1, 1, 1}, d65 = xyz_of(kSrgbWhite);
  EXPECT_NEAR(length(white - d65), 0.0, 1e-14);
  // The Y row is Rec. 709's luminance (Rgb::luminance).
  EXPECT_NEAR(m.m[1][0], 0.2126, 1e-4);
  EXPECT_NEAR(m.m[1][1], 0.7152, 1e-4);
  EXPECT_NEAR(m.m[1][2], 0.0722, 1e-4);
  EXPECT_LT(max_off_identity(linear_srgb_from_xyz() * m), 1e-14);
  EXPECT_LT(max_off_identity(bradford_adaptation(kSrgbWhite, kSrgbWhite)), 1e-14);
}

TEST(Sensor, WhiteBalanceMapsItsIlluminantToWhite) {
  for (double kelvin : {1900.0, 2700.0, 3000.0, 4500.0, 5000.0, 8000.0, 12000.0}) {
    const Vec3 w = linear_srgb_from_xyz() * xyz_of(white_balance_illuminant(kelvin));
    for (double ratio : {1.0, 2.0}) {
      const Rgb out = Sensor(ratio, kelvin).apply({w.x, w.y, w.z});
      EXPECT_NEAR(out.r, ratio, 1e-12) << kelvin;
      EXPECT_NEAR(out.g, ratio, 1e-12) << kelvin;
      EXPECT_NEAR(out.b, ratio, 1e-12) << kelvin;
    }
  }
}

// 6504 K becomes a daylight of 6507.6 K, 5e-5 from D65 in x: the map is the identity to 1e-3
// per entry (measured 5.8e-4); 5000 K is far from it, so the check can fail.
TEST(Sensor, WhiteBalanceAt6504KelvinIsNearlyTheIdentity) {
  EXPECT_LT(max_off_identity(Sensor(1.0, 6504).matrix()), 1e-3);
  EXPECT_GT(max_off_identity(Sensor(1.0, 5000).matrix()), 0.05);
}

TEST(Sensor, ImagingRatioScalesExactlyAndIdentityIsUntouched) {
  const Sensor none, twice(2.0, 0.0), same(1.0, 0.0);
  EXPECT_TRUE(none.is_identity());
  EXPECT_TRUE(same.is_identity());
  EXPECT_FALSE(twice.is_identity());
  const Rgb L{0.123456789, 3.5e-7, 12.25};
  const Rgb a = none.apply(L), b = twice.apply(L);
  EXPECT_EQ(a.r, L.r);
  EXPECT_EQ(a.b, L.b);
  EXPECT_EQ(b.r, 2 * L.r);
  EXPECT_EQ(b.g, 2 * L.g);
  EXPECT_EQ(b.b, 2 * L.b);
  EXPECT_THROW(Sensor(0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(Sensor(1.0, -5.0), std::invalid_argument);
}

TEST(Matrix3, InverseAndRotation) {
  Mat3 m;
  m.m = {{{2, 1, 0.5}, {-1, 3, 0.25}, {0.5, -2, 4}}};
  EXPECT_LT(max_off_identity(m * m.inverse()), 1e-14);
  for (Vec3 from : {Vec3{0, 0, 1}, normalize(Vec3{0.9, 0.1, 0.3}), normalize(Vec3{-0.2, 0.8, 0.5}),
                    normalize(Vec3{0.1, -0.2, -0.97})}) {
    const Mat3 r = rotate_from_to(from, {0, 0, 1});
    EXPECT_LT(length(r * from - Vec3{0, 0, 1}), 1e-14);
    EXPECT_LT(max_off_identity(r * r.transposed()), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14) << "a rotation, not a reflection";
  }
}

}  // namespace
}  // namespace ruleta::render
