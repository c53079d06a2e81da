#include "render/integrators/bdpt_subpaths.h"

#include "render/integrators/camera_connection.h"
#include "render/integrators/interface_crossing.h"

namespace ruleta::render::bdpt {

namespace {
LightSampleContext context_of(const PathVertex& v) {
  if (v.kind == VertexKind::surface) return {v.si.p, v.si.ng, v.si.ns};
  return {v.p(), {}, {}};
}

// Extends `path` (whose last vertex emitted `ray` with solid-angle density pdf_dir) by BSDF
// sampling until it has max_vertices vertices, a ray escapes, or roulette ends it.
void random_walk(const Context& ctx, Ray ray, Rgb beta, double pdf_dir, TransportMode mode,
                 std::size_t max_vertices, PixelSampler& sampler, PathStats& stats,
                 std::vector<PathVertex>& path) {
  const Scene& scene = ctx.scene;
  const double beta0 = beta.max_component();
  bool through_delta = false;  // the last vertex sampled a delta lobe: densities through it are 1
  while (path.size() < max_vertices) {
    // Built in place (no copy of the large vertex or of its interaction): the hit, its BSDF's
    // flags and ω_o in the shading frame, which every connection at this vertex needs.
    PathVertex& cur = path.emplace_back();
    const Vec3 origin = ray.o;
    if (!next_scattering_hit(scene, ray, cur.si, stats)) {  // interfaces crossed, no bounce
      if (mode == TransportMode::radiance && !scene.infinite_lights.empty()) {
        cur.kind = VertexKind::escaped;
        cur.infinite = true;
        cur.si.p = origin;
        cur.w = ray.d;
        cur.beta = beta;
        cur.pdf_fwd = through_delta ? 1.0 : pdf_dir;
      } else {
        path.pop_back();
      }
      return;
    }
    cur.kind = VertexKind::surface;
    cur.set_bsdf(&surface_bsdf(cur.si, BsdfArena::for_this_thread()));
    cur.light = cur.si.area_light;
    cur.beta = beta;
    // The segment d to the previous vertex, formed once for ω_o and the two densities across
    // it (the arithmetic of direction() and to_area_density(): the same bits).
    PathVertex& prev = path[path.size() - 2];
    const Vec3 d = prev.p() - cur.p();
    const double d2 = length_squared(d);
    if (prev.at_infinity()) {
      cur.pdf_fwd = through_delta ? 1.0 : to_area_density(pdf_dir, prev, cur);
      cur.wo_local = cur.si.shading.to_local(prev.w);
    } else {
      cur.pdf_fwd = through_delta ? 1.0 : d2 > 0.0 ? area_density(pdf_dir, cur, d, d2) : 0.0;
      cur.wo_local = cur.si.shading.to_local(normalize(d));
    }
    if (path.size() >= max_vertices) return;

    const Vec3 wo = cur.wo_local;
    const double u_lobe = sampler.get1d();
    const auto bs = cur.bsdf->sample(wo, u_lobe, sampler.get2d(), mode);
    if (!bs || bs->weight.is_black() || !(bs->pdf_solid_angle > 0.0)) return;
    const Vec3 wi = cur.si.shading.to_world(bs->wi);
    cur.sampled_delta = bs->specular;
    through_delta = cur.is_delta() || bs->specular;
    double pdf_rev = 1.0;
    if (through_delta) {
      pdf_dir = 1.0;
    } else {
      pdf_dir = bs->pdf_solid_angle;
      // The reverse density per area at prev (per sr when prev is at infinity).
      pdf_rev = cur.bsdf->pdf_solid_angle(bs->wi, wo, adjoint(mode));
      if (!prev.at_infinity()) pdf_rev = d2 > 0.0 ? area_density(pdf_rev, prev, d, d2) : 0.0;
    }
    prev.pdf_rev = pdf_rev;
    beta *= bs->weight;
    if (mode == TransportMode::importance) beta *= shading_normal_correction(cur.si, cur.si.wo, wi);
    if (beta.is_black()) return;
    ray = cur.si.spawn_ray(wi);
    if (!survives_roulette(beta.max_component() / beta0, int(path.size()) - 2,
                           ctx.settings.roulette_depth, sampler, beta))
      return;
  }
}
}  // namespace

void camera_subpath(const Context& ctx, const Ray& ray, PixelSampler& sampler, PathStats& stats,
                    std::vector<PathVertex>& path) {
  path.clear();
  PathVertex z0;
  z0.kind = VertexKind::camera;
  z0.si.p = ray.o;  // the lens point (the pinhole)
  z0.beta = Rgb(1.0);
  // The lens point's density (1/L, a delta for a pinhole) is the same for every strategy that
  // has it (t ≥ 1; t = 0, hitting the lens, is not used), so it cancels from every MIS ratio.
  z0.pdf_fwd = 1.0;
  path.push_back(z0);
  const double pdf_dir = ctx.scene.camera->pdf_direction(ray.o, ray.d, ctx.margin);
  if (!(pdf_dir > 0.0)) return;
  random_walk(ctx, ray, Rgb(1.0), pdf_dir, TransportMode::radiance,
              std::size_t(ctx.settings.maxdepth) + 2, sampler, stats, path);
}

void light_subpath(const Context& ctx, PixelSampler& sampler, PathStats& stats,
                   std::vector<PathVertex>& path) {
  path.clear();
  const double u_light = sampler.get1d();
  const Vec2 u_pos = sampler.get2d(), u_dir = sampler.get2d();
  const auto chosen = ctx.scene.light_sampler->sample(u_light);
  if (!chosen) return;
  const Light& light = *chosen->light;
  const auto le = light.sample_le(u_pos, u_dir);
  if (!le || le->radiance.is_black() || !(le->pdf_area > 0.0) || !(le->pdf_direction > 0.0)) return;
  // Infinite and distant lights: the origin is on the disk of the bounding sphere ⊥ the direction
  // w toward the light; the vertex stands for the direction w (at infinity), in solid angle.
  const bool at_infinity = light.is_infinite() || le->delta_direction;
  PathVertex y0;
  y0.kind = VertexKind::light;
  y0.light = &light;
  y0.si.p = le->ray.o;
  y0.si.ng = y0.si.ns = le->n_light;
  y0.delta_light = le->delta_position || le->delta_direction;
  y0.infinite = at_infinity;
  y0.w = at_infinity ? -le->ray.d : le->ray.d;
  y0.pdf_fwd = chosen->pmf * (at_infinity ? le->pdf_direction : le->pdf_area);
  y0.beta = le->radiance / (chosen->pmf * le->pdf_area);
  path.push_back(y0);
  // Throughput after the emission: L_e |cos θ_0| / (pmf · p_area · p_dir) (cos θ_0 = 1 on the
  // disk).
  const double cos0 = y0.on_surface() ? std::abs(dot(le->n_light, le->ray.d)) : 1.0;
  random_walk(ctx, le->ray, y0.beta * (cos0 / le->pdf_direction), le->pdf_direction,
              TransportMode::importance, std::size_t(ctx.settings.maxdepth) + 1, sampler, stats,
              path);
  if (path.size() < 2) return;
  path[0].pdf_nee = nee_density(ctx, path[0], path[1]);
  // y_1 from a vertex at infinity: the disk's area density × |cos θ_1| (the walk converted a
  // directional density by 1/d², which does not apply to parallel rays).
  if (at_infinity) path[1].pdf_fwd = emission_density(ctx, path[0], path[1]);
}

double nee_density(const Context& ctx, const Light& light, const PathVertex& x0,
                   const PathVertex& x1) {
  const double pmf = ctx.scene.light_sampler->pmf(light);
  if (light.is_delta()) return pmf;
  if (x0.at_infinity()) return pmf * light.pdf_li_escaped(context_of(x1), x0.w);
  const Vec3 wi = direction(x1, x0);
  const double pdf = light.pdf_li(context_of(x1), wi, x0.si);
  // Solid angle at x1 → area at x0.
  const Vec3 d = x0.p() - x1.p();
  const double d2 = length_squared(d);
  if (!(d2 > 0.0)) return 0.0;
  return pmf * pdf * std::abs(dot(x0.si.ng, d)) / (std::sqrt(d2) * d2);
}

double origin_density(const Context& ctx, const Light& light, const PathVertex& x0,
                      const PathVertex& x1) {
  const double pmf = ctx.scene.light_sampler->pmf(light);
  // At infinity (x0.w toward the light; emitted rays travel −x0.w): the directional density.
  if (x0.at_infinity())
    return pmf * light.pdf_le(Ray{x0.p(), -x0.w, kInfinity}, x0.si.ng).direction;
  return pmf * light.pdf_le(Ray{x0.p(), direction(x0, x1), kInfinity}, x0.si.ng).area;
}

double emission_density(const Context& ctx, const Light& light, const PathVertex& x0,
                        const PathVertex& x1) {
  if (x0.at_infinity()) {
    // The disk's area density 1/(πr²) → area at x1 by |cos θ_1| (parallel rays).
    double pdf = light.pdf_le(Ray{x0.p(), -x0.w, kInfinity}, x0.si.ng).area;
    if (x1.on_surface()) pdf *= std::abs(dot(x1.si.ng, x0.w));
    return pdf;
  }
  const double pdf = light.pdf_le(Ray{x0.p(), direction(x0, x1), kInfinity}, x0.si.ng).direction;
  return to_area_density(pdf, x0, x1);
}

double nee_density(const Context& ctx, const PathVertex& x0, const PathVertex& x1) {
  return nee_density(ctx, *x0.light, x0, x1);
}
double origin_density(const Context& ctx, const PathVertex& x0, const PathVertex& x1) {
  return origin_density(ctx, *x0.light, x0, x1);
}
double emission_density(const Context& ctx, const PathVertex& x0, const PathVertex& x1) {
  return emission_density(ctx, *x0.light, x0, x1);
}

PathVertex as_light_vertex(const PathVertex& x, const Light* light) {
  PathVertex v = x;
  if (x.kind == VertexKind::surface) {
    v.kind = VertexKind::light;
    v.set_bsdf(nullptr);
    v.light = light ? light : x.light;
  } else if (x.kind == VertexKind::escaped) {
    v.light = light;
  }
  return v;
}

}  // namespace ruleta::render::bdpt
