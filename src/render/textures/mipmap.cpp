#include "render/textures/mipmap.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/image.h"

namespace ruleta::render {

namespace {

// The texel of (x, y) after wrapping, or false when it lies outside under WrapMode::black.
bool wrap_coordinates(int& x, int& y, int w, int h, WrapMode wrap) {
  switch (wrap) {
    case WrapMode::repeat:
      x = ((x % w) + w) % w;
      y = ((y % h) + h) % h;
      return true;
    case WrapMode::clamp:
      x = std::clamp(x, 0, w - 1);
      y = std::clamp(y, 0, h - 1);
      return true;
    case WrapMode::black:
      return x >= 0 && x < w && y >= 0 && y < h;
    case WrapMode::octahedral_sphere:
      // Crossing an edge of the octahedral map continues mirrored on the other half.
      if (x < 0) {
        x = -x - 1;
        y = h - 1 - y;
      } else if (x >= w) {
        x = 2 * w - 1 - x;
        y = h - 1 - y;
      }
      if (y < 0) {
        x = w - 1 - x;
        y = -y - 1;
      } else if (y >= h) {
        x = w - 1 - x;
        y = 2 * h - 1 - y;
      }
      x = std::clamp(x, 0, w - 1);
      y = std::clamp(y, 0, h - 1);
      return true;
  }
  return false;
}

// Gaussian falloff of EWA in r² ∈ [0, 1]: e^{−2r²} − e^{−2}.
double ewa_weight(double r2) { return std::exp(-2.0 * r2) - std::exp(-2.0); }

}  // namespace

std::string ColorEncoding::key() const {
  switch (kind) {
    case Kind::linear:
      return "linear";
    case Kind::srgb:
      return "sRGB";
    case Kind::gamma:
      return "gamma " + std::to_string(gamma);
  }
  return "";
}

MIPMap::MIPMap(TexelImage base, ColorEncoding encoding) : encoding_(encoding) {
  if (base.width < 1 || base.height < 1 || base.channels < 1 || base.channels > 4)
    throw std::invalid_argument("MIPMap: an image needs a positive size and 1–4 channels");
  for (int i = 0; i < 256; ++i) {
    const double v = i / 255.0;
    decode_[i] = float(encoding.kind == ColorEncoding::Kind::srgb    ? io::srgb_to_linear(float(v))
                       : encoding.kind == ColorEncoding::Kind::gamma ? std::pow(v, encoding.gamma)
                                                                     : v);
  }
  levels_.push_back(std::move(base));
  while (levels_.back().width > 1 || levels_.back().height > 1) push_half_level();
}

double MIPMap::value(const TexelImage& img, std::size_t i) const {
  switch (img.format) {
    case TexelFormat::u8:
      return decode_[img.u8[i]];
    case TexelFormat::f16: {
      Imath::half h;
      h.setBits(img.f16[i]);
      return double(float(h));
    }
    case TexelFormat::f32:
      return img.f32[i];
  }
  return 0.0;
}

// Level k+1: each texel the mean of the (up to) 2×2 texels of level k it covers, in linear
// values, stored back in the level's format (8-bit through the inverse of its encoding).
void MIPMap::push_half_level() {
  const TexelImage& src = levels_.back();
  TexelImage dst;
  dst.width = std::max(1, (src.width + 1) / 2);
  dst.height = std::max(1, (src.height + 1) / 2);
  dst.channels = src.channels;
  dst.format = src.format;
  const std::size_t n = std::size_t(dst.width) * dst.height * dst.channels;
  if (dst.format == TexelFormat::u8) dst.u8.resize(n);
  if (dst.format == TexelFormat::f16) dst.f16.resize(n);
  if (dst.format == TexelFormat::f32) dst.f32.resize(n);
  for (int y = 0; y < dst.height; ++y)
    for (int x = 0; x < dst.width; ++x)
      for (int c = 0; c < dst.channels; ++c) {
        double sum = 0.0;
        int count = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int sx = 2 * x + dx, sy = 2 * y + dy;
            if (sx >= src.width || sy >= src.height) continue;
            sum += value(src, (std::size_t(sy) * src.width + sx) * src.channels + c);
            ++count;
          }
        const double v = sum / count;
        const std::size_t i = (std::size_t(y) * dst.width + x) * dst.channels + c;
        if (dst.format == TexelFormat::u8) {
          double e = v;
          if (encoding_.kind == ColorEncoding::Kind::srgb) e = io::linear_to_srgb(float(v));
          if (encoding_.kind == ColorEncoding::Kind::gamma) e = std::pow(v, 1.0 / encoding_.gamma);
          dst.u8[i] = std::uint8_t(std::clamp(std::lround(e * 255.0), 0L, 255L));
        } else if (dst.format == TexelFormat::f16) {
          dst.f16[i] = Imath::half(float(v)).bits();
        } else {
          dst.f32[i] = float(v);
        }
      }
  levels_.push_back(std::move(dst));
}

std::size_t MIPMap::base_bytes() const {
  const TexelImage& b = levels_[0];
  return b.u8.size() + 2 * b.f16.size() + 4 * b.f32.size();
}

std::size_t MIPMap::bytes() const {
  std::size_t s = 0;
  for (const auto& l : levels_) s += l.u8.size() + 2 * l.f16.size() + 4 * l.f32.size();
  return s;
}

template <>
Rgb MIPMap::texel<Rgb>(int level, int x, int y, WrapMode wrap) const {
  const TexelImage& img = levels_[level];
  if (!wrap_coordinates(x, y, img.width, img.height, wrap)) return {};
  const std::size_t i = (std::size_t(y) * img.width + x) * img.channels;
  if (img.channels < 3) return Rgb(value(img, i));
  return {value(img, i), value(img, i + 1), value(img, i + 2)};
}

template <>
double MIPMap::texel<double>(int level, int x, int y, WrapMode wrap) const {
  const TexelImage& img = levels_[level];
  if (!wrap_coordinates(x, y, img.width, img.height, wrap)) return 0.0;
  const std::size_t i = (std::size_t(y) * img.width + x) * img.channels;
  if (img.channels < 3) return value(img, i);
  return (value(img, i) + value(img, i + 1) + value(img, i + 2)) / 3.0;
}

Rgb MIPMap::texel_rgb(int level, int x, int y, WrapMode wrap) const {
  return texel<Rgb>(level, x, y, wrap);
}
double MIPMap::texel_scalar(int level, int x, int y, WrapMode wrap) const {
  return texel<double>(level, x, y, wrap);
}

template <class T>
T MIPMap::bilerp(int level, Vec2 st, WrapMode wrap) const {
  const TexelImage& img = levels_[level];
  const double x = st.x * img.width - 0.5, y = st.y * img.height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double dx = x - fx, dy = y - fy;
  const int x0 = int(fx), y0 = int(fy);
  return texel<T>(level, x0, y0, wrap) * ((1 - dx) * (1 - dy)) +
         texel<T>(level, x0 + 1, y0, wrap) * (dx * (1 - dy)) +
         texel<T>(level, x0, y0 + 1, wrap) * ((1 - dx) * dy) +
         texel<T>(level, x0 + 1, y0 + 1, wrap) * (dx * dy);
}

// The ellipse {d : dᵀ M d ≤ 1} spanned by the axes d0, d1 (in texels of `level`), widened by
// one texel so that it covers at least one texel centre; a Gaussian of r² = dᵀ M d weights it.
template <class T>
T MIPMap::ewa(int level, Vec2 st, Vec2 d0, Vec2 d1, WrapMode wrap) const {
  if (level >= levels()) return texel<T>(levels() - 1, 0, 0, wrap);
  const TexelImage& img = levels_[level];
  const double s = st.x * img.width - 0.5, t = st.y * img.height - 0.5;
  d0 = {d0.x * img.width, d0.y * img.height};
  d1 = {d1.x * img.width, d1.y * img.height};
  double A = d0.y * d0.y + d1.y * d1.y + 1.0;
  double B = -2.0 * (d0.x * d0.y + d1.x * d1.y);
  double C = d0.x * d0.x + d1.x * d1.x + 1.0;
  const double inv_f = 1.0 / (A * C - 0.25 * B * B);
  A *= inv_f;
  B *= inv_f;
  C *= inv_f;
  // The ellipse's bounding box: |Δs| ≤ 2√(C det)/det, |Δt| ≤ 2√(A det)/det, det = 4AC − B².
  const double det = 4.0 * A * C - B * B;
  if (!(det > 0.0)) return bilerp<T>(level, st, wrap);
  const double us = 2.0 * std::sqrt(det * C) / det, vs = 2.0 * std::sqrt(det * A) / det;
  const int s0 = int(std::ceil(s - us)), s1 = int(std::floor(s + us));
  const int t0 = int(std::ceil(t - vs)), t1 = int(std::floor(t + vs));
  T sum{};
  double weights = 0.0;
  for (int it = t0; it <= t1; ++it) {
    const double tt = it - t;
    for (int is = s0; is <= s1; ++is) {
      const double ss = is - s;
      const double r2 = A * ss * ss + B * ss * tt + C * tt * tt;
      if (r2 < 1.0) {
        const double w = ewa_weight(r2);
        sum += texel<T>(level, is, it, wrap) * w;
        weights += w;
      }
    }
  }
  return weights > 0.0 ? sum * (1.0 / weights) : bilerp<T>(level, st, wrap);
}

template <class T>
T MIPMap::filter(Vec2 st, const Footprint& d, MipFilter f, WrapMode wrap, double aniso) const {
  if (f == MipFilter::point) {
    const TexelImage& img = levels_[0];
    return texel<T>(0, int(std::floor(st.x * img.width)), int(std::floor(st.y * img.height)), wrap);
  }
  if (f == MipFilter::bilinear) return bilerp<T>(0, st, wrap);
  if (f == MipFilter::trilinear) {
    const double width =
        2.0 * std::max({std::abs(d.dsdx), std::abs(d.dsdy), std::abs(d.dtdx), std::abs(d.dtdy)});
    // The level whose texel spacing matches the width: level L − 1 is one texel across.
    const double level = levels() - 1 + std::log2(std::max(width, 1e-8));
    if (level <= 0.0) return bilerp<T>(0, st, wrap);
    if (level >= levels() - 1) return texel<T>(levels() - 1, 0, 0, wrap);
    const int i = int(std::floor(level));
    const double delta = level - i;
    return bilerp<T>(i, st, wrap) * (1.0 - delta) + bilerp<T>(i + 1, st, wrap) * delta;
  }
  // EWA: major axis d0, minor d1, the ratio limited to max_anisotropy by lengthening the minor.
  Vec2 d0{d.dsdx, d.dtdx}, d1{d.dsdy, d.dtdy};
  if (d0.x * d0.x + d0.y * d0.y < d1.x * d1.x + d1.y * d1.y) std::swap(d0, d1);
  const double longer = std::sqrt(d0.x * d0.x + d0.y * d0.y);
  double shorter = std::sqrt(d1.x * d1.x + d1.y * d1.y);
  if (shorter * aniso < longer && shorter > 0.0) {
    const double scale = longer / (shorter * aniso);
    d1 = {d1.x * scale, d1.y * scale};
    shorter *= scale;
  }
  if (!(shorter > 0.0)) return bilerp<T>(0, st, wrap);
  const double lod = std::max(0.0, levels() - 1 + std::log2(shorter));
  const int i = int(std::floor(lod));
  const double delta = lod - i;
  if (delta == 0.0 || i + 1 >= levels()) return ewa<T>(i, st, d0, d1, wrap);
  return ewa<T>(i, st, d0, d1, wrap) * (1.0 - delta) + ewa<T>(i + 1, st, d0, d1, wrap) * delta;
}

Rgb MIPMap::filter_rgb(Vec2 st, const Footprint& d, MipFilter f, WrapMode wrap,
                       double aniso) const {
  return filter<Rgb>(st, d, f, wrap, aniso);
}
double MIPMap::filter_scalar(Vec2 st, const Footprint& d, MipFilter f, WrapMode wrap,
                             double aniso) const {
  return filter<double>(st, d, f, wrap, aniso);
}

}  // namespace ruleta::render
