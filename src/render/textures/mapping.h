// Texture mappings (pbrt-v4's TextureMapping2D/3D): a hit's texture coordinates and their
// per-pixel derivatives, which image textures filter over and checkerboards antialias with.
//   uv           (s, t) = (su·u + du, sv·v + dv)                     "uscale vscale udelta vdelta"
//   spherical    (s, t) = (θ/π, φ/2π) of p in texture space about its origin
//   cylindrical  (s, t) = ((π + atan2(y, x))/2π, z) of p in texture space
//   planar       (s, t) = (du + (p − 0)·v1, dv + (p − 0)·v2)          "v1 v2 udelta vdelta"
// Texture space is the space of the Texture directive (its CTM maps it to world space).
#pragma once

#include <string>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/textures/texture.h"
#include "render/transform.h"

namespace ruleta::render {

struct TexCoord2D {
  Vec2 st;
  double dsdx = 0.0, dsdy = 0.0, dtdx = 0.0, dtdy = 0.0;
};

class TextureMapping2D {
 public:
  enum class Kind { uv, spherical, cylindrical, planar };

  static TextureMapping2D uv(double su = 1, double sv = 1, double du = 0, double dv = 0);
  // Reads "mapping" and its parameters; `texture_from_world` maps world to texture space.
  static TextureMapping2D from_params(const io::ParamSet& params,
                                      const Transform& texture_from_world, const std::string& what);

  TexCoord2D map(const TextureEvalContext& ctx) const;

 private:
  Kind kind_ = Kind::uv;
  double su_ = 1, sv_ = 1, du_ = 0, dv_ = 0;
  Vec3 v1_{1, 0, 0}, v2_{0, 1, 0};
  Transform texture_from_world_;
};

// 3-D textures (checkerboard dimension 3, the noise textures): p in texture space and its
// derivatives.
struct TexCoord3D {
  Vec3 p, dpdx, dpdy;
};

class TextureMapping3D {
 public:
  explicit TextureMapping3D(const Transform& texture_from_world = {}) : t_(texture_from_world) {}
  TexCoord3D map(const TextureEvalContext& ctx) const {
    return {t_.point(ctx.p), t_.vector(ctx.dpdx), t_.vector(ctx.dpdy)};
  }

 private:
  Transform t_;
};

}  // namespace ruleta::render
