// Sensor: what the film does to radiance before it keeps it — pbrt-v4's PixelSensor for its rgb
// film with the "cie1931" sensor, in an RGB renderer (docs/cameras.md, "Exposure"):
//   pixel = k · M_sRGB←XYZ · B · M_XYZ←sRGB · L,   k = exposure time · ISO / 100,
// with B the von Kries white balance in Bradford's cone space (Lam 1985) from the white of the
// illuminant of a colour temperature to sRGB's white D65, or no B when no temperature is given.
// The illuminant of temperature T is pbrt-v4's: a CIE daylight (D-series) illuminant of
// correlated colour temperature T' = T · 1.4388/1.4380 (the second radiation constant's revision),
// a blackbody of T' below 4000 K, where the D series is not defined. Their chromaticities come
// from formulas (no spectral tables): the CIE daylight locus (CIE 15:2004, §3.1) and Kim et al.'s
// cubic fit of the Planckian locus (2002), which pbrt-v4 finds by integrating the spectra
// against the colour matching functions instead (to ~1e-4 in x and y).
#pragma once

#include "render/matrix3.h"
#include "render/spectrum.h"

namespace ruleta::render {

struct Chromaticity {
  double x = 0.0, y = 0.0;
};

inline constexpr Chromaticity kSrgbWhite{0.3127, 0.3290};  // D65 as IEC 61966-2-1 rounds it

// CIE daylight locus: x_D(T) a cubic in 1/T (4000–7000 K and 7000–25000 K; the second piece
// extrapolated above), y_D = −3 x_D² + 2.87 x_D − 0.275.
Chromaticity daylight_chromaticity(double cct);
// Kim et al. (2002): the Planckian locus as cubics in 1/T and x, 1667–25000 K (clamped to it).
Chromaticity planckian_chromaticity(double kelvin);
// pbrt-v4's white-balance illuminant of temperature T (its Spectra::D): daylight of
// T·1.4388/1.4380, a blackbody below 4000 K of that.
Chromaticity white_balance_illuminant(double kelvin);

// XYZ of chromaticity c with luminance Y = 1.
Vec3 xyz_of(Chromaticity c);
// Linear sRGB ↔ XYZ, from the sRGB primaries and kSrgbWhite (so (1,1,1) is that white, Y = 1).
const Mat3& xyz_from_linear_srgb();
const Mat3& linear_srgb_from_xyz();
// The von Kries adaptation in XYZ that takes the white `from` to the white `to` (Bradford).
Mat3 bradford_adaptation(Chromaticity from, Chromaticity to);

class Sensor {
 public:
  Sensor() = default;  // k = 1, no white balance: pixels are radiance
  // k = imaging_ratio; white balance from white_balance_kelvin (0: none).
  Sensor(double imaging_ratio, double white_balance_kelvin);

  bool is_identity() const { return kind_ == Kind::identity; }
  double imaging_ratio() const { return ratio_; }
  // The whole map, k included (identity·k without white balance).
  const Mat3& matrix() const { return m_; }

  Rgb apply(const Rgb& L) const {
    switch (kind_) {
      case Kind::identity:
        return L;
      case Kind::scale:
        return L * ratio_;
      case Kind::matrix:
        break;
    }
    const Vec3 v = m_ * Vec3{L.r, L.g, L.b};
    return {v.x, v.y, v.z};
  }

 private:
  enum class Kind { identity, scale, matrix };
  Kind kind_ = Kind::identity;
  double ratio_ = 1.0;
  Mat3 m_;
};

}  // namespace ruleta::render
