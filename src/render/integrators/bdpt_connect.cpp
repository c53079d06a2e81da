#include "render/integrators/bdpt_connect.h"

#include <cmath>

#include "render/integrators/bdpt_recorder.h"
#include "render/integrators/camera_connection.h"
#include "render/integrators/interface_crossing.h"

namespace ruleta::render::bdpt {

namespace {
LightSampleContext context_of(const PathVertex& v) {
  if (v.kind == VertexKind::surface) return {v.si.p, v.si.ng, v.si.ns};
  return {v.p(), {}, {}};
}

// Bsdf::evaluate at a surface vertex v toward `w` (world; wi = w in its shading frame), with f
// times its shading cosine (importance transport adds Veach's shading-normal correction): one
// BSDF call for the value of the contribution and the two densities the connection changes at v
// (of wi from v's predecessor side in `mode`, of the predecessor from wi in the adjoint), per sr.
BsdfEval scatter(const PathVertex& v, Vec3 w, Vec3 wi, TransportMode mode) {
  BsdfEval e = v.bsdf->evaluate(v.wo_local, wi, mode);
  e.f *= std::abs(wi.z);
  if (mode == TransportMode::importance) e.f *= shading_normal_correction(v.si, v.si.wo, w);
  return e;
}

// The density (area at `prev`, v's own previous sub-path vertex) with which the surface vertex v,
// arrived at from the connection, generates `prev`: the reverse density of its BSDF call.
double pdf_onward(const PathVertex& v, const BsdfEval& at_v, const PathVertex& prev) {
  if (v.is_delta()) return 1.0;
  return to_area_density(at_v.pdf_reverse, v, prev);
}

// A fresh next-event sample seen from vertex `from` (a surface, or the camera), written into `v`
// (only the fields a light vertex uses). False when there is none.
bool sample_light_vertex(const Context& ctx, const PathVertex& from, PixelSampler& sampler,
                         PathVertex& v, Rgb& Le_over_pdf) {
  const double u_light = sampler.get1d();
  const Vec2 u = sampler.get2d();
  const auto chosen = ctx.scene.light_sampler->sample(u_light);
  if (!chosen) return false;
  // From the camera (t = 1): depth-0 paths of non-delta lights belong to s = 0 (bdpt_mis.h).
  if (from.kind == VertexKind::camera && !chosen->light->is_delta()) return false;
  const auto ls = chosen->light->sample_li(context_of(from), u);
  if (!ls || !(ls->pdf_solid_angle > 0.0) || ls->radiance.is_black()) return false;
  v.kind = VertexKind::light;
  v.light = chosen->light;
  v.set_bsdf(nullptr);
  v.si.p = ls->p_light;
  v.si.ng = v.si.ns = ls->n_light;
  v.delta_light = ls->delta;
  v.infinite = std::isinf(ls->distance);
  v.w = ls->wi;
  // Origin density: per area on a light; per sr (the emitted direction) for a light at infinity.
  v.pdf_fwd = chosen->pmf * (v.infinite ? ls->pdf_emit_direction : ls->pdf_emit_area);
  v.pdf_rev = 0.0;
  v.pdf_nee = chosen->pmf * ls->pdf_solid_angle;
  // Per area for a light with an area (an invisible area light's sample is `delta` for MIS,
  // its density still per sr); a delta position keeps its discrete probability.
  if (!chosen->light->is_delta() && !v.infinite && v.on_surface())
    v.pdf_nee *= std::abs(dot(ls->n_light, ls->wi)) / (ls->distance * ls->distance);
  const double pdf_solid_angle = chosen->pmf * ls->pdf_solid_angle;
  Le_over_pdf = ls->radiance / pdf_solid_angle;
  return true;
}

// The visibility ray between a (surface or camera) vertex and a light sample / other vertex.
Ray segment(const PathVertex& a, const PathVertex& b) {
  if (b.at_infinity())
    return a.kind == VertexKind::surface ? a.si.spawn_ray(b.w) : Ray{a.p(), b.w, kInfinity};
  const Vec3 target = b.kind == VertexKind::surface ? b.si.offset_origin(a.p() - b.p()) : b.p();
  if (a.kind == VertexKind::surface) return a.si.spawn_ray_to(target);
  return Ray{a.p(), target - a.p(), 1.0 - 1e-6};
}

// The full path's densities in `mv` (x_0 … x_{n−1}, n = s + t), as stored by the sub-paths;
// x_0 is `first` (the next-event sample when s = 1).
void stored_densities(std::span<const PathVertex> light, int s, std::span<const PathVertex> camera,
                      int t, const PathVertex* first, std::vector<MisVertex>& mv) {
  mv.resize(std::size_t(s + t));
  for (int i = 0; i < s; ++i) {
    const PathVertex& v = i == 0 ? *first : light[i];
    mv[i] = {v.pdf_fwd, v.pdf_rev, v.mis_delta()};
  }
  for (int k = 0; k < t; ++k) {
    const PathVertex& v = camera[t - 1 - k];
    mv[s + k] = {v.pdf_rev, v.pdf_fwd, v.mis_delta()};
  }
}
}  // namespace

std::optional<Contribution> connect(const Context& ctx, std::span<const PathVertex> light, int s,
                                    std::span<const PathVertex> camera, int t,
                                    const Light* escaped_light, PixelSampler& sampler,
                                    PathStats& stats, Scratch& scratch, BdptRecorder* recorder,
                                    const CameraSample& cs) {
  const Scene& scene = ctx.scene;
  const Camera& cam = *scene.camera;
  // t = 1 joins the light sub-path to a point on the lens of its own (pbrt-v4 samples one per
  // connection): z_0 moved to it; a pinhole's only point is z_0 itself.
  const bool fresh_lens_point = t == 1 && cam.has_lens();
  if (fresh_lens_point) scratch.lens = camera[0];
  const PathVertex& pt = fresh_lens_point ? scratch.lens : camera[t - 1];
  const PathVertex* ptm = t >= 2 ? &camera[t - 2] : nullptr;
  const PathVertex* qs = nullptr;
  const PathVertex* qsm = s >= 2 ? &light[s - 2] : nullptr;
  Contribution c;
  auto& mv = scratch.mis;
  MisPath mis;
  mis.max_light_vertices = ctx.settings.max_light_vertices;

  if (s == 0) {
    // z_{t−1} as the light vertex x_0: an emitting surface, or an escaped ray.
    const Light* emitter = pt.at_infinity() ? escaped_light : pt.light;
    if (!emitter) return std::nullopt;
    c.unweighted = pt.at_infinity()
                       ? pt.beta * emitter->escaped_radiance(Ray{pt.p(), pt.w, kInfinity})
                       : pt.beta * emitter->radiance(pt.si, pt.si.wo);
    if (c.unweighted.is_black()) return std::nullopt;
    stored_densities(light, 0, camera, t, nullptr, mv);
    mis.light_at_infinity = pt.at_infinity();
    mis.pdf_origin = origin_density(ctx, *emitter, pt, *ptm);
    mis.pdf_nee = nee_density(ctx, *emitter, pt, *ptm);
    mv[0].delta = false;
    if (t >= 2) mv[1].pdf_light = emission_density(ctx, *emitter, pt, *ptm);
  } else if (s == 1) {
    if (!pt.connectible() || pt.kind == VertexKind::light) return std::nullopt;
    Rgb Le_over_pdf;
    PathVertex& y0 = scratch.nee;
    if (fresh_lens_point) scratch.lens.si.p = cam.lens_point(lens_sample(cam, sampler));
    if (!sample_light_vertex(ctx, pt, sampler, y0, Le_over_pdf)) return std::nullopt;
    qs = &y0;
    const Vec3 wi = y0.w;  // unit, from pt toward the light
    BsdfEval at_pt;
    if (t == 1) {
      const auto dir = camera_direction(cam, pt.p(), wi, ctx.margin);
      if (!dir) return std::nullopt;
      c.splat = true;
      c.raster = dir->raster;
      c.unweighted = Le_over_pdf * (dir->importance * dot(wi, cam.forward()));
    } else {
      at_pt = scatter(pt, wi, pt.si.shading.to_local(wi), TransportMode::radiance);
      c.unweighted = pt.beta * at_pt.f * Le_over_pdf;
    }
    if (c.unweighted.is_black()) return std::nullopt;
    if (crossing_blocked(scene, segment(pt, y0), stats)) return std::nullopt;
    stored_densities(light, 1, camera, t, &y0, mv);
    mis.pdf_origin = y0.pdf_fwd;
    mis.pdf_nee = y0.pdf_nee;
    mis.delta_light = y0.delta_light;
    mis.light_at_infinity = y0.at_infinity();
    mv[0].delta = mv[1].delta = false;
    if (y0.at_infinity()) {
      // From infinity: the origin disk's area density × |cos| at pt; pt → y_0 per sr.
      mv[1].pdf_light = pdf_next(y0, nullptr, pt, cam, ctx.margin, TransportMode::importance);
      // pt → y_0 per sr (no area conversion at infinity); y_0 → pt → z_{t−2} (importance).
      mv[0].pdf_camera = pt.kind == VertexKind::camera
                             ? pdf_next(pt, ptm, y0, cam, ctx.margin, TransportMode::radiance)
                         : pt.is_delta() ? 1.0
                                         : at_pt.pdf;
      if (ptm) mv[2].pdf_light = pdf_onward(pt, at_pt, *ptm);
    } else {
      mv[1].pdf_light = pdf_next(y0, nullptr, pt, cam, ctx.margin, TransportMode::importance);
      if (t == 1) {
        mv[0].pdf_camera = pdf_next(pt, ptm, y0, cam, ctx.margin, TransportMode::radiance);
      } else {
        // pt → y_0 (radiance) and y_0 → pt → z_{t−2} (importance), from the BSDF call of the
        // contribution (toward the sampled direction wi to y_0).
        const Vec3 d = y0.p() - pt.p();
        const double d2 = length_squared(d);
        mv[0].pdf_camera = pt.is_delta() ? 1.0
                           : d2 > 0.0    ? area_density(at_pt.pdf, y0, d, d2)
                                         : 0.0;
        mv[2].pdf_light = pdf_onward(pt, at_pt, *ptm);
      }
    }
  } else {
    qs = &light[s - 1];
    if (!qs->connectible() || !pt.connectible() || pt.at_infinity()) return std::nullopt;
    if (t == 1) {
      const auto cc = connect_to_camera(cam, qs->p(), lens_sample(cam, sampler), ctx.margin);
      if (!cc) return std::nullopt;
      if (fresh_lens_point) scratch.lens.si.p = cc->p_lens;
      c.splat = true;
      c.raster = cc->raster;
      const Vec3 wq =
          qs->si.shading.to_local(cc->wi);  // toward the camera (= direction(qs, camera))
      const BsdfEval at_q = scatter(*qs, cc->wi, wq, TransportMode::importance);
      c.unweighted =
          qs->beta * at_q.f * (cc->importance * cc->cos_camera / (cc->distance * cc->distance));
      if (c.unweighted.is_black()) return std::nullopt;
      if (crossing_blocked(scene, segment(*qs, pt), stats)) return std::nullopt;
      stored_densities(light, s, camera, t, &light[0], mv);
      mv[s].pdf_light = qs->is_delta() ? 1.0 : to_area_density(at_q.pdf, *qs, pt);
      // The camera's density of y_{s−1}: pdf_dir toward it (−wi, the direction of cc), per area.
      mv[s - 1].pdf_camera = to_area_density(cc->pdf_direction, pt, *qs);
      mv[s - 2].pdf_camera = pdf_onward(*qs, at_q, *qsm);
    } else {
      // One segment d = z_{t−1} − y_{s−1} serves the two BSDFs and the four densities the
      // connection changes, each direction taken into each shading frame once.
      const Vec3 d = pt.p() - qs->p();
      const double d2 = length_squared(d);
      if (!(d2 > 0.0)) return std::nullopt;
      const Vec3 w = d / std::sqrt(d2);  // qs → pt (= normalize(d))
      const Vec3 wq = qs->si.shading.to_local(w), wp = pt.si.shading.to_local(-w);
      const BsdfEval at_q = scatter(*qs, w, wq, TransportMode::importance);
      const BsdfEval at_p = scatter(pt, -w, wp, TransportMode::radiance);
      c.unweighted = qs->beta * at_q.f * at_p.f * pt.beta * (1.0 / d2);
      if (c.unweighted.is_black()) return std::nullopt;
      if (crossing_blocked(scene, segment(*qs, pt), stats)) return std::nullopt;
      stored_densities(light, s, camera, t, &light[0], mv);
      // y_{s−1} → z_{t−1} (importance) and z_{t−1} → y_{s−1} (radiance), per area at the end.
      mv[s].pdf_light = qs->is_delta() ? 1.0 : area_density(at_q.pdf, pt, d, d2);
      mv[s - 1].pdf_camera = pt.is_delta() ? 1.0 : area_density(at_p.pdf, *qs, -d, d2);
      // y_{s−1} → z_{t−1} → z_{t−2} (importance) and z_{t−1} → y_{s−1} → y_{s−2} (radiance).
      mv[s + 1].pdf_light = pdf_onward(pt, at_p, *ptm);
      mv[s - 2].pdf_camera = pdf_onward(*qs, at_q, *qsm);
    }
    const PathVertex& x0 = light[0];
    mis.pdf_origin = x0.pdf_fwd;
    mis.pdf_nee = x0.pdf_nee;
    mis.delta_light = x0.delta_light;
    mis.light_at_infinity = x0.at_infinity();
    mv[s - 1].delta = mv[s].delta = false;
  }
  mis.vertices = mv;
  c.weight = strategy_weight(mis, s, ctx.settings.heuristic);

  if (recorder) {
    auto& full = scratch.full;
    full.clear();
    for (int i = 0; i < s; ++i) full.push_back((i == 0 && s == 1) ? *qs : light[i]);
    for (int k = 0; k < t; ++k) full.push_back(t == 1 ? pt : camera[t - 1 - k]);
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

MisPath full_path_densities(const Context& ctx, std::span<const PathVertex> x,
                            std::vector<MisVertex>& out) {
  const int n = int(x.size());
  const Camera& cam = *ctx.scene.camera;
  out.assign(std::size_t(n), MisVertex{});
  for (int i = 0; i < n; ++i) {
    out[i].delta = i > 0 && i < n - 1 && x[i].mis_delta();
    if (i >= 1)
      out[i].pdf_light =
          i == 1 ? emission_density(ctx, x[0], x[1])
                 : pdf_next(x[i - 1], &x[i - 2], x[i], cam, ctx.margin, TransportMode::importance);
    if (i <= n - 2)
      out[i].pdf_camera = pdf_next(x[i + 1], i + 2 < n ? &x[i + 2] : nullptr, x[i], cam, ctx.margin,
                                   TransportMode::radiance);
    else
      out[i].pdf_camera = 1.0;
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
