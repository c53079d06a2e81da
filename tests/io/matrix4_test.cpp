#include "io/pbrt/matrix4.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ruleta::io {
namespace {

void expect_near(const std::array<double, 3>& a, const std::array<double, 3>& b,
                 double tol = 1e-12) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

void expect_near(const Matrix4& a, const Matrix4& b, double tol = 1e-12) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a.m[i][j], b.m[i][j], tol) << i << "," << j;
}

TEST(Matrix4, PbrtListIsColumnMajor) {
  const double v[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1};
  const Matrix4 m = Matrix4::from_pbrt_list(v);
  expect_near(m.apply_point({0, 0, 0}), {5, 6, 7});
  EXPECT_EQ(m, Matrix4::translate(5, 6, 7));
}

TEST(Matrix4, ProductAppliesRightFactorFirst) {
  const Matrix4 m = Matrix4::translate(1, 0, 0) * Matrix4::scale(2, 2, 2);
  expect_near(m.apply_point({1, 1, 1}), {3, 2, 2});
  expect_near(m.apply_vector({1, 1, 1}), {2, 2, 2});
}

TEST(Matrix4, RotateIsRightHanded) {
  expect_near(Matrix4::rotate(90, 0, 0, 1).apply_vector({1, 0, 0}), {0, 1, 0});
  expect_near(Matrix4::rotate(90, 1, 0, 0).apply_vector({0, 1, 0}), {0, 0, 1});
  expect_near(Matrix4::rotate(90, 0, 2, 0).apply_vector({0, 0, 1}), {1, 0, 0});  // axis normalised
  EXPECT_THROW(Matrix4::rotate(10, 0, 0, 0), std::invalid_argument);
  const Matrix4 r = Matrix4::rotate(33, 1, 2, 3);
  expect_near(r * r.transpose(), Matrix4::identity());
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

TEST(Matrix4, InverseAndDeterminant) {
  const Matrix4 m =
      Matrix4::translate(1, -2, 3) * Matrix4::rotate(40, 1, 1, 0) * Matrix4::scale(2, -3, 0.5);
  EXPECT_NEAR(m.determinant(), -3.0, 1e-12);
  EXPECT_TRUE(m.swaps_handedness());
  const auto inv = m.inverse();
  ASSERT_TRUE(inv);
  expect_near(m * *inv, Matrix4::identity(), 1e-12);
  EXPECT_FALSE(Matrix4::scale(1, 0, 1).inverse().has_value());
  // Normals: the inverse transpose keeps them perpendicular to transformed tangents.
  const std::array<double, 3> n{0, 0, 1}, t{1, 1, 0};
  const auto tn = Matrix4::apply_normal(*inv, n);
  const auto tt = m.apply_vector(t);
  EXPECT_NEAR(tn[0] * tt[0] + tn[1] * tt[1] + tn[2] * tt[2], 0.0, 1e-12);
}

TEST(Matrix4, LookAtFollowsPbrt) {
  // Camera at (1,2,3) looking at the origin with up +y.
  const Matrix4 cfw = Matrix4::look_at({1, 2, 3}, {0, 0, 0}, {0, 1, 0});
  expect_near(cfw.apply_point({1, 2, 3}), {0, 0, 0});
  const double d = std::sqrt(14.0);
  expect_near(cfw.apply_point({0, 0, 0}), {0, 0, d}, 1e-12);  // +z is forward
  const auto wfc = *cfw.inverse();
  // Columns of world-from-camera: right = normalize(cross(up, dir)), newUp, dir.
  const std::array<double, 3> dir{-1 / d, -2 / d, -3 / d};
  const std::array<double, 3> right_raw{1 * dir[2] - 0 * dir[1], 0 * dir[0] - 0 * dir[2],
                                        0 * dir[1] - 1 * dir[0]};
  const double rl = std::hypot(right_raw[0], right_raw[1], right_raw[2]);
  expect_near(wfc.apply_vector({1, 0, 0}),
              {right_raw[0] / rl, right_raw[1] / rl, right_raw[2] / rl});
  expect_near(wfc.apply_vector({0, 0, 1}), dir);
  EXPECT_GT(wfc.apply_vector({0, 1, 0})[1], 0.0);  // camera up has a positive world-y part
  EXPECT_THROW(Matrix4::look_at({0, 0, 0}, {0, 1, 0}, {0, 1, 0}), std::invalid_argument);
  EXPECT_THROW(Matrix4::look_at({0, 0, 0}, {0, 0, 0}, {0, 1, 0}), std::invalid_argument);
}

TEST(Matrix4, PerspectiveMapsTheFovEdgeToOne) {
  const Matrix4 p = Matrix4::perspective(90, 1e-2, 1000);
  const auto e = p.apply_point({1, 0, 1});  // 45° off axis at z = 1
  EXPECT_NEAR(e[0], 1.0, 1e-12);
  EXPECT_NEAR(p.apply_point({0, 0, 1e-2})[2], 0.0, 1e-12);
  EXPECT_NEAR(p.apply_point({0, 0, 1000})[2], 1.0, 1e-12);
}

}  // namespace
}  // namespace ruleta::io
