#include "render/sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ruleta::render {

Chromaticity daylight_chromaticity(double cct) {
  const double t = 1.0 / cct, t2 = t * t, t3 = t2 * t;
  const double x = cct <= 7000.0 ? -4.6070e9 * t3 + 2.9678e6 * t2 + 0.09911e3 * t + 0.244063
                                 : -2.0064e9 * t3 + 1.9018e6 * t2 + 0.24748e3 * t + 0.237040;
  return {x, -3.0 * x * x + 2.870 * x - 0.275};
}

Chromaticity planckian_chromaticity(double kelvin) {
  const double k = std::clamp(kelvin, 1667.0, 25000.0);
  const double t = 1.0 / k, t2 = t * t, t3 = t2 * t;
  const double x = k <= 4000.0 ? -0.2661239e9 * t3 - 0.2343589e6 * t2 + 0.8776956e3 * t + 0.179910
                               : -3.0258469e9 * t3 + 2.1070379e6 * t2 + 0.2226347e3 * t + 0.240390;
  const double x2 = x * x, x3 = x2 * x;
  double y;
  if (k <= 2222.0)
    y = -1.1063814 * x3 - 1.34811020 * x2 + 2.18555832 * x - 0.20219683;
  else if (k <= 4000.0)
    y = -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * x - 0.16748867;
  else
    y = 3.0817580 * x3 - 5.87338670 * x2 + 3.75112997 * x - 0.37001483;
  return {x, y};
}

Chromaticity white_balance_illuminant(double kelvin) {
  const double cct = kelvin * 1.4388 / 1.4380;
  return cct < 4000.0 ? planckian_chromaticity(cct) : daylight_chromaticity(cct);
}

Vec3 xyz_of(Chromaticity c) { return {c.x / c.y, 1.0, (1.0 - c.x - c.y) / c.y}; }

namespace {
// The RGB → XYZ matrix of primaries r, g, b and white w: the primaries' XYZ (Y = 1) as columns,
// each scaled so that RGB (1, 1, 1) is w with Y = 1.
Mat3 rgb_to_xyz(Chromaticity r, Chromaticity g, Chromaticity b, Chromaticity w) {
  const Vec3 pr = xyz_of(r), pg = xyz_of(g), pb = xyz_of(b);
  Mat3 p;
  p.m = {{{pr.x, pg.x, pb.x}, {pr.y, pg.y, pb.y}, {pr.z, pg.z, pb.z}}};
  const Vec3 s = p.inverse() * xyz_of(w);
  return p * Mat3::diagonal(s.x, s.y, s.z);
}

// Bradford's cone responses from XYZ (Lam 1985).
Mat3 bradford() {
  Mat3 m;
  m.m = {{{0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}}};
  return m;
}
}  // namespace

const Mat3& xyz_from_linear_srgb() {
  static const Mat3 m = rgb_to_xyz({0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}, kSrgbWhite);
  return m;
}

const Mat3& linear_srgb_from_xyz() {
  static const Mat3 m = xyz_from_linear_srgb().inverse();
  return m;
}

Mat3 bradford_adaptation(Chromaticity from, Chromaticity to) {
  static const Mat3 lms_from_xyz = bradford(), xyz_from_lms = bradford().inverse();
  const Vec3 src = lms_from_xyz * xyz_of(from), dst = lms_from_xyz * xyz_of(to);
  return xyz_from_lms * Mat3::diagonal(dst.x / src.x, dst.y / src.y, dst.z / src.z) * lms_from_xyz;
}

Sensor::Sensor(double imaging_ratio, double white_balance_kelvin) : ratio_(imaging_ratio) {
  if (!(imaging_ratio > 0.0 && std::isfinite(imaging_ratio)))
    throw std::invalid_argument("sensor: the imaging ratio must be positive and finite");
  if (!(white_balance_kelvin >= 0.0 && std::isfinite(white_balance_kelvin)))
    throw std::invalid_argument("sensor: the white balance temperature must be 0 or positive");
  if (white_balance_kelvin > 0.0) {
    const Mat3 b = bradford_adaptation(white_balance_illuminant(white_balance_kelvin), kSrgbWhite);
    m_ = Mat3::diagonal(ratio_, ratio_, ratio_) * linear_srgb_from_xyz() * b *
         xyz_from_linear_srgb();
    kind_ = Kind::matrix;
  } else if (imaging_ratio != 1.0) {
    m_ = Mat3::diagonal(ratio_, ratio_, ratio_);
    kind_ = Kind::scale;
  }
}

}  // namespace ruleta::render
