#include "render/textures/mapping.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ruleta::render {

TextureMapping2D TextureMapping2D::uv(double su, double sv, double du, double dv) {
  TextureMapping2D m;
  m.su_ = su;
  m.sv_ = sv;
  m.du_ = du;
  m.dv_ = dv;
  return m;
}

TextureMapping2D TextureMapping2D::from_params(const io::ParamSet& params,
                                               const Transform& texture_from_world,
                                               const std::string& what) {
  static const std::vector<std::string> kinds = {"uv", "spherical", "cylindrical", "planar"};
  const std::string type = params.get_string("mapping", "uv");
  TextureMapping2D m;
  m.texture_from_world_ = texture_from_world;
  if (type == "uv") {
    m = uv(params.get_float("uscale", 1.0), params.get_float("vscale", 1.0),
           params.get_float("udelta", 0.0), params.get_float("vdelta", 0.0));
  } else if (type == "spherical") {
    m.kind_ = Kind::spherical;
  } else if (type == "cylindrical") {
    m.kind_ = Kind::cylindrical;
  } else if (type == "planar") {
    m.kind_ = Kind::planar;
    const auto v1 = params.get_vector3("v1", {1, 0, 0}), v2 = params.get_vector3("v2", {0, 1, 0});
    m.v1_ = {v1[0], v1[1], v1[2]};
    m.v2_ = {v2[0], v2[1], v2[2]};
    m.du_ = params.get_float("udelta", 0.0);
    m.dv_ = params.get_float("vdelta", 0.0);
  } else {
    const io::Param* p = params.find("mapping");
    throw io::ParseError(p->loc, what + ": unknown texture mapping '" +
                                     io::quote_for_message(type) + "'" +
                                     io::did_you_mean(type, kinds) +
                                     "; the mappings are uv, spherical, cylindrical, planar");
  }
  return m;
}

TexCoord2D TextureMapping2D::map(const TextureEvalContext& ctx) const {
  switch (kind_) {
    case Kind::uv:
      return {{su_ * ctx.uv.x + du_, sv_ * ctx.uv.y + dv_},
              su_ * ctx.dudx,
              su_ * ctx.dudy,
              sv_ * ctx.dvdx,
              sv_ * ctx.dvdy};
    case Kind::spherical: {
      const Vec3 p = texture_from_world_.point(ctx.p);
      const Vec3 dpdx = texture_from_world_.vector(ctx.dpdx);
      const Vec3 dpdy = texture_from_world_.vector(ctx.dpdy);
      const double x2y2 = p.x * p.x + p.y * p.y, r2 = x2y2 + p.z * p.z;
      const double sxy = std::sqrt(x2y2), r = std::sqrt(r2);
      if (!(r > 0.0)) return {};
      double phi = std::atan2(p.y, p.x);
      if (phi < 0.0) phi += 2.0 * kPi;
      // s = θ/π with θ = acos(z/r): ∂θ/∂p = (xz/√(x²+y²), yz/√(x²+y²), −√(x²+y²))/r²;
      // t = φ/2π: ∂φ/∂p = (−y, x, 0)/(x² + y²).
      const Vec3 dsdp =
          sxy > 0.0 ? Vec3{p.x * p.z / sxy, p.y * p.z / sxy, -sxy} * (1.0 / (kPi * r2)) : Vec3{};
      const Vec3 dtdp = x2y2 > 0.0 ? Vec3{-p.y, p.x, 0.0} * (1.0 / (2.0 * kPi * x2y2)) : Vec3{};
      return {{std::acos(std::clamp(p.z / r, -1.0, 1.0)) / kPi, phi / (2.0 * kPi)},
              dot(dsdp, dpdx),
              dot(dsdp, dpdy),
              dot(dtdp, dpdx),
              dot(dtdp, dpdy)};
    }
    case Kind::cylindrical: {
      const Vec3 p = texture_from_world_.point(ctx.p);
      const Vec3 dpdx = texture_from_world_.vector(ctx.dpdx);
      const Vec3 dpdy = texture_from_world_.vector(ctx.dpdy);
      const double x2y2 = p.x * p.x + p.y * p.y;
      const Vec3 dsdp = x2y2 > 0.0 ? Vec3{-p.y, p.x, 0.0} * (1.0 / (2.0 * kPi * x2y2)) : Vec3{};
      return {{(kPi + std::atan2(p.y, p.x)) / (2.0 * kPi), p.z},
              dot(dsdp, dpdx),
              dot(dsdp, dpdy),
              dpdx.z,
              dpdy.z};
    }
    case Kind::planar: {
      const Vec3 p = texture_from_world_.point(ctx.p);
      const Vec3 dpdx = texture_from_world_.vector(ctx.dpdx);
      const Vec3 dpdy = texture_from_world_.vector(ctx.dpdy);
      return {{du_ + dot(p, v1_), dv_ + dot(p, v2_)},
              dot(v1_, dpdx),
              dot(v1_, dpdy),
              dot(v2_, dpdx),
              dot(v2_, dpdy)};
    }
  }
  return {};
}

}  // namespace ruleta::render
