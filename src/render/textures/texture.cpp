#include "render/textures/texture.h"

#include <algorithm>
#include <cmath>

#include "render/interaction.h"

namespace ruleta::render {

TextureEvalContext texture_context(const SurfaceInteraction& si,
                                   const TextureFootprint* footprint) {
  TextureEvalContext ctx;
  ctx.p = si.p;
  ctx.n = si.ns;
  ctx.uv = si.uv;
  if (!footprint) return ctx;
  footprint->dp_dxy(si.p, si.ng, ctx.dpdx, ctx.dpdy);
  // Least squares for (du/dx, dv/dx) in dpdx ≈ dpdu·du/dx + dpdv·dv/dx: the normal equations
  // AᵀA [du dv]ᵀ = Aᵀ dpdx with A = [dpdu dpdv].
  const double ata00 = dot(si.dpdu, si.dpdu), ata01 = dot(si.dpdu, si.dpdv),
               ata11 = dot(si.dpdv, si.dpdv);
  const double det = ata00 * ata11 - ata01 * ata01;
  if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return ctx;
  const double inv = 1.0 / det;
  const auto solve = [&](Vec3 d, double& du, double& dv) {
    const double b0 = dot(si.dpdu, d), b1 = dot(si.dpdv, d);
    du = std::clamp((ata11 * b0 - ata01 * b1) * inv, -1e8, 1e8);
    dv = std::clamp((ata00 * b1 - ata01 * b0) * inv, -1e8, 1e8);
    if (!std::isfinite(du)) du = 0.0;
    if (!std::isfinite(dv)) dv = 0.0;
  };
  solve(ctx.dpdx, ctx.dudx, ctx.dvdx);
  solve(ctx.dpdy, ctx.dudy, ctx.dvdy);
  return ctx;
}

}  // namespace ruleta::render
