// Rgb: radiance, importance, reflectance and throughput in linear sRGB. Ruleta renders in RGB
// (pbrt-v4 is spectral; against its renders of Bitterli's scenes the difference is ~1 % on
// diffuse surfaces and a little more on coloured conductors: docs/rendering.md).
#pragma once

#include <algorithm>
#include <cmath>

namespace ruleta::render {

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;

  constexpr Rgb() = default;
  constexpr Rgb(double r_, double g_, double b_) : r(r_), g(g_), b(b_) {}
  constexpr explicit Rgb(double v) : r(v), g(v), b(v) {}

  constexpr Rgb& operator+=(const Rgb& o) {
    r += o.r;
    g += o.g;
    b += o.b;
    return *this;
  }
  constexpr Rgb& operator*=(const Rgb& o) {
    r *= o.r;
    g *= o.g;
    b *= o.b;
    return *this;
  }
  constexpr Rgb& operator*=(double s) {
    r *= s;
    g *= s;
    b *= s;
    return *this;
  }
  constexpr double operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }

  constexpr bool is_black() const { return r == 0.0 && g == 0.0 && b == 0.0; }
  constexpr double max_component() const { return std::max(r, std::max(g, b)); }
  constexpr double average() const { return (r + g + b) / 3.0; }
  // Rec. 709 / sRGB luminance Y.
  constexpr double luminance() const { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }
  bool is_finite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
};

constexpr Rgb operator+(Rgb a, const Rgb& b) { return a += b; }
constexpr Rgb operator-(const Rgb& a, const Rgb& b) { return {a.r - b.r, a.g - b.g, a.b - b.b}; }
constexpr Rgb operator*(Rgb a, const Rgb& b) { return a *= b; }
constexpr Rgb operator*(Rgb a, double s) { return a *= s; }
constexpr Rgb operator*(double s, Rgb a) { return a *= s; }
constexpr Rgb operator/(const Rgb& a, double s) { return {a.r / s, a.g / s, a.b / s}; }
constexpr Rgb operator/(const Rgb& a, const Rgb& b) {
  return {b.r != 0 ? a.r / b.r : 0.0, b.g != 0 ? a.g / b.g : 0.0, b.b != 0 ? a.b / b.b : 0.0};
}
inline Rgb sqrt(const Rgb& a) { return {std::sqrt(a.r), std::sqrt(a.g), std::sqrt(a.b)}; }
inline Rgb exp(const Rgb& a) { return {std::exp(a.r), std::exp(a.g), std::exp(a.b)}; }

}  // namespace ruleta::render
