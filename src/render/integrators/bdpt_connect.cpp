#include "render/integrators/bdpt_connect.h"

#include <cmath>

#include "render/integrators/bdpt_recorder.h"
#include "render/integrators/camera_connection.h"

namespace ruleta::render::bdpt {

namespace {
LightSampleContext context_of(const PathVertex& v) {
  if (v.kind == VertexKind::surface) return {v.si.p, v.si.ng, v.si.ns};
  return {v.p(), {}, {}};
}

// f at a surface vertex toward `w` (world), with its shading cosine; importance transport adds
// Veach's shading-normal correction.
Rgb scatter(const PathVertex& v, Vec3 w, TransportMode mode) {
  const Vec3 wo = v.si.shading.to_local(v.si.wo), wi = v.si.shading.to_local(w);
  Rgb f = v.bsdf->f(wo, wi, mode) * std::abs(wi.z);
  if (mode == TransportMode::importance) f *= shading_normal_correction(v.si, v.si.wo, w);
  return f;
}

// A fresh next-event sample seen from vertex `from` (a surface, or the camera).
std::optional<PathVertex> sample_light_vertex(const Context& ctx, const PathVertex& from, PixelSampler& sampler,
                                              Rgb& Le_over_pdf, double& pdf_solid_angle) {
  const double u_light = sampler.get1d();
  const Vec2 u = sampler.get2d();
  const auto chosen = ctx.scene.light_sampler->sample(u_light);
  if (!chosen) return std::nullopt;
  const auto ls = chosen->light->sample_li(context_of(from), u);
  if (!ls || !(ls->pdf_solid_angle > 0.0) || ls->radiance.is_black()) return std::nullopt;
  PathVertex v;
  v.kind = VertexKind::light;
  v.light = chosen->light;
  v.si.p = ls->p_light;
  v.si.ng = v.si.ns = ls->n_light;
  v.delta_light = ls->delta;
  v.infinite = std::isinf(ls->distance);
  v.w = ls->wi;
  v.pdf_fwd = chosen->pmf * ls->pdf_emit_area;
  v.pdf_nee = chosen->pmf * ls->pdf_solid_angle;
  if (!ls->delta && !v.infinite && v.on_surface())
    v.pdf_nee *= std::abs(dot(ls->n_light, ls->wi)) / (ls->distance * ls->distance);
  pdf_solid_angle = chosen->pmf * ls->pdf_solid_angle;
  Le_over_pdf = ls->radiance / pdf_solid_angle;
  return v;
}

// The visibility ray between a (surface or camera) vertex and a light sample / other vertex.
Ray segment(const PathVertex& a, const PathVertex& b) {
  if (b.at_infinity()) return a.kind == VertexKind::surface ? a.si.spawn_ray(b.w) : Ray{a.p(), b.w, kInfinity};
  const Vec3 target = b.kind == VertexKind::surface ? b.si.offset_origin(a.p() - b.p()) : b.p();
  if (a.kind == VertexKind::surface) return a.si.spawn_ray_to(target);
  return Ray{a.p(), target - a.p(), 1.0 - 1e-6};
}
}  // namespace

std::optional<Contribution> connect(const Context& ctx, std::span<const PathVertex> light, int s,
                                    std::span<const PathVertex> camera, int t, const Light* escaped_light,
                                    PixelSampler& sampler, PathStats& stats, Scratch& scratch,
                                    BdptRecorder* recorder, const CameraSample& cs) {
  const Scene& scene = ctx.scene;
  const PerspectiveCamera& cam = *scene.camera;
  const PathVertex& pt = camera[t - 1];
  const PathVertex* ptm = t >= 2 ? &camera[t - 2] : nullptr;
  std::optional<PathVertex> sampled;  // s = 1
  const PathVertex* qs = nullptr;
  const PathVertex* qsm = s >= 2 ? &light[s - 2] : nullptr;
  Contribution c;

  if (s == 0) {
    if (pt.at_infinity()) {
      c.unweighted = pt.beta * escaped_light->escaped_radiance(Ray{pt.p(), pt.w, kInfinity});
    } else {
      if (!pt.light) return std::nullopt;
      c.unweighted = pt.beta * pt.light->radiance(pt.si, pt.si.wo);
    }
  } else if (s == 1) {
    if (!pt.connectible() || pt.kind == VertexKind::light) return std::nullopt;
    Rgb Le_over_pdf;
    double pdf = 0.0;
    sampled = sample_light_vertex(ctx, pt, sampler, Le_over_pdf, pdf);
    if (!sampled) return std::nullopt;
    qs = &*sampled;
    const Vec3 wi = sampled->w;  // unit, from pt toward the light
    if (t == 1) {
      const auto raster = cam.raster_of_direction(wi, ctx.margin);
      if (!raster) return std::nullopt;
      c.splat = true;
      c.raster = *raster;
      c.unweighted = Le_over_pdf * (cam.importance(wi, ctx.margin) * dot(wi, cam.forward()));
    } else {
      c.unweighted = pt.beta * scatter(pt, wi, TransportMode::radiance) * Le_over_pdf;
    }
    if (c.unweighted.is_black()) return std::nullopt;
    ++stats.rays, ++stats.shadow_rays;
    if (scene.occluded(segment(pt, *sampled))) return std::nullopt;
  } else {
    qs = &light[s - 1];
    if (!qs->connectible() || !pt.connectible() || pt.at_infinity()) return std::nullopt;
    if (t == 1) {
      const auto cc = connect_to_camera(cam, qs->p(), ctx.margin);
      if (!cc) return std::nullopt;
      c.splat = true;
      c.raster = cc->raster;
      c.unweighted = qs->beta * scatter(*qs, cc->wi, TransportMode::importance) *
                     (cc->importance * cc->cos_camera / (cc->distance * cc->distance));
    } else {
      const Vec3 d = pt.p() - qs->p();
      const double d2 = length_squared(d);
      if (!(d2 > 0.0)) return std::nullopt;
      const Vec3 w = d / std::sqrt(d2);  // qs → pt
      c.unweighted = qs->beta * scatter(*qs, w, TransportMode::importance) * scatter(pt, -w, TransportMode::radiance) *
                     pt.beta * (1.0 / d2);
    }
    if (c.unweighted.is_black()) return std::nullopt;
    ++stats.rays, ++stats.shadow_rays;
    if (scene.occluded(segment(*qs, pt))) return std::nullopt;
  }
  if (c.unweighted.is_black()) return std::nullopt;

  // The full path's densities: stored ones, then the four the connection changes.
  const int n = s + t;
  auto& mv = scratch.mis;
  mv.assign(std::size_t(n), MisVertex{});
  for (int i = 0; i < s; ++i) {
    const PathVertex& v = (i == 0 && s == 1) ? *sampled : light[i];
    mv[i] = {v.pdf_fwd, v.pdf_rev, v.is_delta()};
  }
  for (int k = 0; k < t; ++k) {
    const PathVertex& v = camera[t - 1 - k];
    mv[s + k] = {v.pdf_rev, v.pdf_fwd, v.is_delta()};
  }
  MisPath mis;
  mis.vertices = mv;
  mis.max_light_vertices = ctx.settings.max_light_vertices;
  if (s == 0) {
    const PathVertex x0 = as_light_vertex(pt, escaped_light);
    mis.light_at_infinity = x0.at_infinity();
    mis.pdf_origin = origin_density(ctx, x0, *ptm);
    mis.pdf_nee = nee_density(ctx, x0, *ptm);
    mv[0].delta = false;
    if (n >= 2) mv[1].pdf_light = emission_density(ctx, x0, *ptm);
  } else {
    const PathVertex& x0 = s == 1 ? *sampled : light[0];
    mis.pdf_origin = x0.pdf_fwd;
    mis.pdf_nee = x0.pdf_nee;
    mis.delta_light = x0.delta_light;
    mis.light_at_infinity = x0.at_infinity();
    mv[s - 1].delta = mv[s].delta = false;
    mv[s].pdf_light = qs->at_infinity() ? 0.0 : pdf_next(*qs, qsm, pt, cam, ctx.margin, TransportMode::importance);
    mv[s - 1].pdf_camera = pdf_next(pt, ptm, *qs, cam, ctx.margin, TransportMode::radiance);
    if (ptm) mv[s + 1].pdf_light = qs->at_infinity() ? 0.0 : pdf_next(pt, qs, *ptm, cam, ctx.margin, TransportMode::importance);
    if (qsm) mv[s - 2].pdf_camera = pdf_next(*qs, &pt, *qsm, cam, ctx.margin, TransportMode::radiance);
  }
  c.weight = strategy_weight(mis, s, ctx.settings.heuristic);

  if (recorder) {
    auto& full = scratch.full;
    full.clear();
    for (int i = 0; i < s; ++i) full.push_back((i == 0 && s == 1) ? *sampled : light[i]);
    for (int k = 0; k < t; ++k) full.push_back(camera[t - 1 - k]);
    if (s == 0) full[0] = as_light_vertex(pt, escaped_light);
    StrategyRecord r;
    r.s = s, r.t = t, r.sample = cs, r.splat = c.splat, r.raster = c.raster;
    r.unweighted = c.unweighted, r.weight = c.weight;
    r.path = full;
    r.mis = &mis;
    recorder->record(r);
  }
  return c;
}

MisPath full_path_densities(const Context& ctx, std::span<const PathVertex> x, std::vector<MisVertex>& out) {
  const int n = int(x.size());
  const PerspectiveCamera& cam = *ctx.scene.camera;
  out.assign(std::size_t(n), MisVertex{});
  for (int i = 0; i < n; ++i) {
    out[i].delta = i > 0 && i < n - 1 && x[i].is_delta();
    if (i >= 1) out[i].pdf_light = i == 1 ? emission_density(ctx, x[0], x[1])
                                          : pdf_next(x[i - 1], &x[i - 2], x[i], cam, ctx.margin, TransportMode::importance);
    if (i <= n - 2) out[i].pdf_camera = pdf_next(x[i + 1], i + 2 < n ? &x[i + 2] : nullptr, x[i], cam, ctx.margin,
                                                 TransportMode::radiance);
    else out[i].pdf_camera = 1.0;
  }
  MisPath m;
  m.vertices = out;
  m.pdf_origin = origin_density(ctx, x[0], x[1]);
  m.pdf_nee = nee_density(ctx, x[0], x[1]);
  m.delta_light = x[0].delta_light;
  m.light_at_infinity = x[0].at_infinity();
  m.max_light_vertices = ctx.settings.max_light_vertices;
  return m;
}

}  // namespace ruleta::render::bdpt
