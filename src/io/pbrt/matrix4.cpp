#include "io/pbrt/matrix4.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace ruleta::io {

namespace {
using D3 = std::array<double, 3>;
D3 sub(const D3& a, const D3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
D3 cross(const D3& a, const D3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double length(const D3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
D3 normalize(const D3& a) {
  const double l = length(a);
  return {a[0] / l, a[1] / l, a[2] / l};
}
}  // namespace

Matrix4 Matrix4::identity() {
  Matrix4 r;
  for (int i = 0; i < 4; ++i) r.m[i][i] = 1.0;
  return r;
}

Matrix4 Matrix4::from_rows(std::span<const double, 16> v) {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.m[i][j] = v[4 * i + j];
  return r;
}

Matrix4 Matrix4::from_pbrt_list(std::span<const double, 16> v) { return from_rows(v).transpose(); }

Matrix4 Matrix4::translate(double dx, double dy, double dz) {
  Matrix4 r = identity();
  r.m[0][3] = dx;
  r.m[1][3] = dy;
  r.m[2][3] = dz;
  return r;
}

Matrix4 Matrix4::scale(double sx, double sy, double sz) {
  Matrix4 r = identity();
  r.m[0][0] = sx;
  r.m[1][1] = sy;
  r.m[2][2] = sz;
  return r;
}

Matrix4 Matrix4::rotate(double degrees, double x, double y, double z) {
  const double len = length({x, y, z});
  if (!(len > 0.0) || !std::isfinite(len))
    throw std::invalid_argument("rotation axis must be a non-zero finite vector");
  const D3 a{x / len, y / len, z / len};
  const double theta = degrees * std::numbers::pi / 180.0;
  const double s = std::sin(theta), c = std::cos(theta), t = 1.0 - c;
  Matrix4 r = identity();
  r.m[0][0] = a[0] * a[0] + (1 - a[0] * a[0]) * c;
  r.m[0][1] = a[0] * a[1] * t - a[2] * s;
  r.m[0][2] = a[0] * a[2] * t + a[1] * s;
  r.m[1][0] = a[0] * a[1] * t + a[2] * s;
  r.m[1][1] = a[1] * a[1] + (1 - a[1] * a[1]) * c;
  r.m[1][2] = a[1] * a[2] * t - a[0] * s;
  r.m[2][0] = a[0] * a[2] * t - a[1] * s;
  r.m[2][1] = a[1] * a[2] * t + a[0] * s;
  r.m[2][2] = a[2] * a[2] + (1 - a[2] * a[2]) * c;
  return r;
}

Matrix4 Matrix4::look_at(const D3& eye, const D3& look, const D3& up) {
  const D3 d = sub(look, eye);
  if (!(length(d) > 0.0) || !std::isfinite(length(d)))
    throw std::invalid_argument("LookAt: eye and look point are the same");
  if (!(length(up) > 0.0) || !std::isfinite(length(up)))
    throw std::invalid_argument("LookAt: the up vector is zero");
  const D3 dir = normalize(d);
  const D3 r = cross(normalize(up), dir);
  if (!(length(r) > 1e-12))
    throw std::invalid_argument("LookAt: the up vector is parallel to the viewing direction");
  const D3 right = normalize(r);
  const D3 new_up = cross(dir, right);
  Matrix4 world_from_camera = identity();
  for (int i = 0; i < 3; ++i) {
    world_from_camera.m[i][0] = right[i];
    world_from_camera.m[i][1] = new_up[i];
    world_from_camera.m[i][2] = dir[i];
    world_from_camera.m[i][3] = eye[i];
  }
  // The inverse of a rigid motion [R | e] is [Rᵀ | −Rᵀe]: exact, no elimination needed.
  Matrix4 camera_from_world = identity();
  for (int i = 0; i < 3; ++i) {
    double t = 0.0;
    for (int j = 0; j < 3; ++j) {
      camera_from_world.m[i][j] = world_from_camera.m[j][i];
      t -= world_from_camera.m[j][i] * eye[j];
    }
    camera_from_world.m[i][3] = t;
  }
  return camera_from_world;
}

Matrix4 Matrix4::perspective(double fov_degrees, double n, double f) {
  Matrix4 persp;
  persp.m[0][0] = 1.0;
  persp.m[1][1] = 1.0;
  persp.m[2][2] = f / (f - n);
  persp.m[2][3] = -f * n / (f - n);
  persp.m[3][2] = 1.0;
  const double inv_tan = 1.0 / std::tan(fov_degrees * std::numbers::pi / 360.0);
  return scale(inv_tan, inv_tan, 1.0) * persp;
}

Matrix4 Matrix4::operator*(const Matrix4& b) const {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += m[i][k] * b.m[k][j];
      r.m[i][j] = s;
    }
  return r;
}

Matrix4 Matrix4::transpose() const {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
  return r;
}

double Matrix4::determinant() const {
  // Laplace expansion along the first row with 3×3 minors.
  auto minor3 = [&](int skip_col) {
    int c[3], k = 0;
    for (int j = 0; j < 4; ++j)
      if (j != skip_col) c[k++] = j;
    const auto& a = m;
    return a[1][c[0]] * (a[2][c[1]] * a[3][c[2]] - a[2][c[2]] * a[3][c[1]]) -
           a[1][c[1]] * (a[2][c[0]] * a[3][c[2]] - a[2][c[2]] * a[3][c[0]]) +
           a[1][c[2]] * (a[2][c[0]] * a[3][c[1]] - a[2][c[1]] * a[3][c[0]]);
  };
  double det = 0.0;
  for (int j = 0; j < 4; ++j) det += (j % 2 ? -1.0 : 1.0) * m[0][j] * minor3(j);
  return det;
}

std::optional<Matrix4> Matrix4::inverse() const {
  Matrix4 a = *this, inv = identity();
  // The pivot threshold is relative to the entries that decide singularity: all but the
  // translation column (an affine matrix is singular exactly when its 3×3 part is), so a large
  // translation — a camera 1e14 from the origin — does not make a rotation look singular.
  double scale_max = 0.0, all_max = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      all_max = std::max(all_max, std::abs(m[i][j]));
      if (j < 3 || i == 3) scale_max = std::max(scale_max, std::abs(m[i][j]));
    }
  if (!(scale_max > 0.0) || !std::isfinite(all_max)) return std::nullopt;
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 4; ++r)
      if (std::abs(a.m[r][col]) > std::abs(a.m[pivot][col])) pivot = r;
    if (std::abs(a.m[pivot][col]) <= 1e-14 * scale_max) return std::nullopt;
    std::swap(a.m[pivot], a.m[col]);
    std::swap(inv.m[pivot], inv.m[col]);
    const double p = a.m[col][col];
    for (int j = 0; j < 4; ++j) {
      a.m[col][j] /= p;
      inv.m[col][j] /= p;
    }
    for (int r = 0; r < 4; ++r) {
      if (r == col) continue;
      const double f = a.m[r][col];
      if (f == 0.0) continue;
      for (int j = 0; j < 4; ++j) {
        a.m[r][j] -= f * a.m[col][j];
        inv.m[r][j] -= f * inv.m[col][j];
      }
    }
  }
  return inv;
}

bool Matrix4::is_identity() const { return *this == identity(); }

bool Matrix4::swaps_handedness() const {
  const auto& a = m;
  const double det3 = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                      a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                      a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return det3 < 0.0;
}

std::array<double, 3> Matrix4::apply_point(const std::array<double, 3>& p) const {
  std::array<double, 4> r{};
  for (int i = 0; i < 4; ++i) r[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  if (r[3] == 1.0) return {r[0], r[1], r[2]};
  return {r[0] / r[3], r[1] / r[3], r[2] / r[3]};
}

std::array<double, 3> Matrix4::apply_vector(const std::array<double, 3>& v) const {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return r;
}

std::array<double, 3> Matrix4::apply_normal(const Matrix4& inv, const std::array<double, 3>& n) {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) r[i] = inv.m[0][i] * n[0] + inv.m[1][i] * n[1] + inv.m[2][i] * n[2];
  return r;
}

}  // namespace ruleta::io
