#include "render/materials/normal_perturbation.h"

#include <cmath>
#include <stdexcept>

#include "render/factory_support.h"
#include "render/textures/image_file.h"

namespace ruleta::render {

void NormalPerturbation::apply(SurfaceInteraction& si) const {
  Vec3 dpdu, dpdv;
  derivatives(si, dpdu, dpdv);
  set_shading_geometry(si, dpdu, dpdv);
}

void set_shading_geometry(SurfaceInteraction& si, Vec3 dpdu, Vec3 dpdv) {
  const Vec3 c = cross(dpdu, dpdv);
  const double len2 = length_squared(c);
  if (!(len2 > 0.0) || !std::isfinite(len2)) return;
  const Vec3 ns = face_forward(c / std::sqrt(len2), si.ng);
  si.ns = ns;
  si.shading = Frame::from_normal_tangent(ns, dpdu);
}

void shading_derivatives(const SurfaceInteraction& si, Vec3& dpdu, Vec3& dpdv) {
  dpdu = si.dpdu - si.ns * dot(si.dpdu, si.ns);
  dpdv = si.vertex_normals ? cross(si.ns, dpdu) : si.dpdv - si.ns * dot(si.dpdv, si.ns);
}

void BumpMap::derivatives(const SurfaceInteraction& si, Vec3& dpdu, Vec3& dpdv) const {
  shading_derivatives(si, dpdu, dpdv);
  const TextureEvalContext ctx = texture_context(si, footprint_);
  double du = 0.5 * (std::abs(ctx.dudx) + std::abs(ctx.dudy));
  if (du == 0.0) du = 0.0005;
  double dv = 0.5 * (std::abs(ctx.dvdx) + std::abs(ctx.dvdy));
  if (dv == 0.0) dv = 0.0005;
  TextureEvalContext shifted = ctx;
  shifted.p = ctx.p + dpdu * du;
  shifted.uv = ctx.uv + Vec2{du, 0.0};
  const double d_u = d_->evaluate(shifted);
  shifted.p = ctx.p + dpdv * dv;
  shifted.uv = ctx.uv + Vec2{0.0, dv};
  const double d_v = d_->evaluate(shifted);
  const double d = d_->evaluate(ctx);
  dpdu = dpdu + si.ns * ((d_u - d) / du);
  dpdv = dpdv + si.ns * ((d_v - d) / dv);
}

NormalMap::NormalMap(std::shared_ptr<const MIPMap> image) : image_(std::move(image)) {
  if (!image_ || image_->channels() < 3)
    throw std::invalid_argument("a normal map needs an image with R, G and B channels");
}

Vec3 NormalMap::tangent_normal(Vec2 uv) const {
  const Rgb c =
      image_->filter_rgb({uv.x, 1.0 - uv.y}, {}, MipFilter::bilinear, WrapMode::repeat, 1.0);
  const Vec3 n{2.0 * c.r - 1.0, 2.0 * c.g - 1.0, 2.0 * c.b - 1.0};
  const double len2 = length_squared(n);
  return len2 > 0.0 ? n / std::sqrt(len2) : Vec3{0, 0, 1};
}

void NormalMap::derivatives(const SurfaceInteraction& si, Vec3& dpdu, Vec3& dpdv) const {
  shading_derivatives(si, dpdu, dpdv);
  const Frame f = Frame::from_normal_tangent(si.ns, dpdu);
  const Vec3 n = f.to_world(tangent_normal(si.uv));
  const double ulen = length(dpdu), vlen = length(dpdv);
  const Vec3 u = Frame::from_normal_tangent(n, dpdu).s;  // normalize(∂p/∂u ⟂ n′)
  dpdu = u * ulen;
  dpdv = normalize(cross(n, u)) * vlen;
}

std::shared_ptr<const NormalPerturbation> normal_perturbation_input(const MaterialContext& ctx,
                                                                    NormalMapImages& images) {
  const FloatTexture* d = ctx.textures.scalar(ctx.params, "displacement", ctx.what);
  if (const io::Param* p = ctx.params.find("normalmap")) {
    const std::string file = ctx.params.get_filename("normalmap");
    if (file.empty()) throw io::ParseError(p->loc, ctx.what + ": \"normalmap\" needs a file name");
    return located(p->loc, ctx.what + ": normalmap: ", [&] {
      std::shared_ptr<const MIPMap>& image = images[file];
      if (!image) {
        // pbrt-v4 asks for linear values; its reader still decodes 8-bit non-PNG files as sRGB.
        TextureImageFile f = read_texture_image(file);
        const ColorEncoding decoding =
            texel_decoding(f, ColorEncoding{ColorEncoding::Kind::linear});
        image = std::make_shared<const MIPMap>(std::move(f.image), decoding);
      }
      return std::make_shared<const NormalMap>(image);
    });
  }
  if (!d || d->constant()) return nullptr;
  return std::make_shared<const BumpMap>(d, ctx.textures.footprint);
}

}  // namespace ruleta::render
