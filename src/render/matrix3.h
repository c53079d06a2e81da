// Mat3: a 3×3 matrix (row-major) for the few linear maps the renderer builds once and applies
// often: the rotation of a camera's differential rays (cameras/camera.h) and the colour
// matrices of the film's sensor (sensor.h), the direction maps of goniometric and projection
// lights (lights/positional.h).
#pragma once

#include <array>

#include "render/geometry.h"

namespace ruleta::render {

struct Mat3 {
  std::array<std::array<double, 3>, 3> m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

  static constexpr Mat3 diagonal(double a, double b, double c) {
    Mat3 r;
    r.m = {{{a, 0, 0}, {0, b, 0}, {0, 0, c}}};
    return r;
  }
  constexpr Vec3 operator*(Vec3 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  constexpr Mat3 operator*(const Mat3& o) const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r.m[i][j] = m[i][0] * o.m[0][j] + m[i][1] * o.m[1][j] + m[i][2] * o.m[2][j];
    return r;
  }
  constexpr Mat3 transposed() const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m[j][i];
    return r;
  }
  constexpr double determinant() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
  // The inverse by the adjugate (the caller keeps away from singular matrices).
  constexpr Mat3 inverse() const {
    const double d = determinant();
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        // Cofactor of m[j][i], with the cyclic index trick giving the sign.
        const int a = (j + 1) % 3, b = (j + 2) % 3, c = (i + 1) % 3, e = (i + 2) % 3;
        r.m[i][j] = (m[a][c] * m[b][e] - m[a][e] * m[b][c]) / d;
      }
    return r;
  }
};

// The rotation taking the unit vector `from` to the unit vector `to`, as the product of two
// reflections through an intermediate coordinate axis r (Möller & Hughes 1999): H_u with
// u = r − from swaps from and r, then H_v with v = r − to swaps r and to. r is an axis along
// which both vectors have a component below 0.72 in magnitude, so neither u nor v is small.
// pbrt-v4 builds its RotateFromTo the same way, so its camera differentials (camera.h) and
// these have the same roll about `to`.
inline Mat3 rotate_from_to(Vec3 from, Vec3 to) {
  Vec3 r{0, 0, 1};
  if (std::abs(from.x) < 0.72 && std::abs(to.x) < 0.72)
    r = {1, 0, 0};
  else if (std::abs(from.y) < 0.72 && std::abs(to.y) < 0.72)
    r = {0, 1, 0};
  const Vec3 u = r - from, v = r - to;
  const double uu = dot(u, u), vv = dot(v, v), uv = dot(u, v);
  const double ua[3] = {u.x, u.y, u.z}, va[3] = {v.x, v.y, v.z};
  Mat3 h;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      h.m[i][j] = (i == j ? 1.0 : 0.0) - 2.0 / uu * ua[i] * ua[j] - 2.0 / vv * va[i] * va[j] +
                  4.0 * uv / (uu * vv) * va[i] * ua[j];
  return h;
}

}  // namespace ruleta::render
