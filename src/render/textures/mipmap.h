// MIPMap: an image texture's pyramid and its filters (pbrt-v4's MIPMap; Williams 1983,
// "Pyramidal parametrics"; Heckbert 1989, "Fundamentals of texture mapping and image warping"
// for EWA).
//
// Texels keep the precision the file stores: 8-bit images stay 8-bit (decoded through their
// encoding — sRGB, linear or a gamma — by a table when read), half images stay half, the rest
// are float. Level k+1 halves level k (rounding up; a 2×2 box average in linear values,
// re-encoded), down to 1×1: the pyramid costs at most 4/3 of the base level's texels — no
// resampling to a power of two first.
//
// Lookups take texture coordinates st ∈ [0,1]² (t = 0 at the top row, as images are stored)
// and, for trilinear and EWA, the footprint's derivatives:
//   point      the nearest base texel
//   bilinear   bilinear interpolation of the base level (texel centres at (i + ½)/w)
//   trilinear  bilinear on the two levels around log2 of the footprint's width
//              w = 2 max(|∂s/∂x|, |∂s/∂y|, |∂t/∂x|, |∂t/∂y|), blended linearly
//   ewa        a Gaussian-weighted average over the footprint ellipse, its eccentricity limited
//              to `max_anisotropy`, on the two levels around the minor axis' length
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/geometry.h"
#include "render/spectrum.h"

namespace ruleta::render {

enum class TexelFormat { u8, f16, f32 };
enum class WrapMode { repeat, black, clamp, octahedral_sphere };
enum class MipFilter { point, bilinear, trilinear, ewa };

// How 8-bit values map to linear ones (other formats are linear).
struct ColorEncoding {
  enum class Kind { linear, srgb, gamma } kind = Kind::srgb;
  double gamma = 1.0;
  std::string key() const;  // "linear", "sRGB", "gamma 2.2"
};

// One decoded image as a loader hands it over: rows top to bottom, channels interleaved.
struct TexelImage {
  int width = 0, height = 0, channels = 0;  // channels 1–4
  TexelFormat format = TexelFormat::f32;
  std::vector<std::uint8_t> u8;    // format u8: width·height·channels bytes
  std::vector<std::uint16_t> f16;  // format f16: IEEE half bits
  std::vector<float> f32;          // format f32
};

class MIPMap {
 public:
  MIPMap(TexelImage base, ColorEncoding encoding);

  int levels() const { return int(levels_.size()); }
  int width(int level = 0) const { return levels_[level].width; }
  int height(int level = 0) const { return levels_[level].height; }
  int channels() const { return levels_[0].channels; }
  TexelFormat format() const { return levels_[0].format; }
  // Bytes held by all levels (the memory test: ≤ 1.4 × the base level's).
  std::size_t bytes() const;
  std::size_t base_bytes() const;

  // Linear RGB (grey images repeat their channel; a fourth channel is ignored) or a scalar
  // (the channel of a one-channel image, else the mean of R, G, B).
  Rgb texel_rgb(int level, int x, int y, WrapMode wrap) const;
  double texel_scalar(int level, int x, int y, WrapMode wrap) const;

  struct Footprint {
    double dsdx = 0, dsdy = 0, dtdx = 0, dtdy = 0;
  };
  Rgb filter_rgb(Vec2 st, const Footprint& d, MipFilter filter, WrapMode wrap,
                 double max_anisotropy) const;
  double filter_scalar(Vec2 st, const Footprint& d, MipFilter filter, WrapMode wrap,
                       double max_anisotropy) const;

 private:
  template <class T>
  T filter(Vec2 st, const Footprint& d, MipFilter filter, WrapMode wrap, double aniso) const;
  template <class T>
  T texel(int level, int x, int y, WrapMode wrap) const;
  template <class T>
  T bilerp(int level, Vec2 st, WrapMode wrap) const;
  template <class T>
  T ewa(int level, Vec2 st, Vec2 d0, Vec2 d1, WrapMode wrap) const;

  // Linear value of channel c of texel i (an index into the level's array).
  double value(const TexelImage& img, std::size_t i) const;
  void push_half_level();

  std::vector<TexelImage> levels_;
  ColorEncoding encoding_;
  float decode_[256];  // 8-bit code → linear
};

}  // namespace ruleta::render
