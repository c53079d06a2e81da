#include "render/lights/diffuse_area.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mc/warps.h"
#include "render/alpha.h"
#include "render/factory_support.h"
#include "render/spectrum_params.h"

namespace ruleta::render {

namespace {
Rgb checked_radiance(Rgb L, double scale) {
  if (!L.is_finite() || L.r < 0 || L.g < 0 || L.b < 0)
    throw std::invalid_argument("diffuse area light: L must be finite and non-negative");
  if (!std::isfinite(scale) || scale < 0)
    throw std::invalid_argument("diffuse area light: scale must be finite and non-negative");
  return L * scale;
}
}  // namespace

DiffuseAreaLight::DiffuseAreaLight(const Triangle& triangle, Rgb L, double scale, bool twosided,
                                   TriangleSampling sampling)
    : is_sphere_(false),
      triangle_(prepare_triangle(triangle)),
      sampling_(sampling),
      Le_(checked_radiance(L, scale)),
      twosided_(twosided),
      area_(triangle.area()),
      inv_area_(1.0 / area_) {
  if (!(area_ > 0.0) || !std::isfinite(area_))
    throw std::invalid_argument("diffuse area light: degenerate triangle");
  if (!twosided && triangle_.constant_normal) emitting_side_ = triangle_.oriented;
}

DiffuseAreaLight::DiffuseAreaLight(const SphereShape& sphere, Rgb L, double scale, bool twosided)
    : is_sphere_(true),
      sphere_(prepare_sphere(sphere)),
      Le_(checked_radiance(L, scale)),
      twosided_(twosided),
      area_(sphere.area()),
      inv_area_(1.0 / area_) {
  sphere.validate();
}

DiffuseAreaLight::DiffuseAreaLight(std::shared_ptr<const AnalyticShape> shape, Rgb L, double scale,
                                   bool twosided)
    : is_sphere_(false),
      sampling_(TriangleSampling::area),
      Le_(checked_radiance(L, scale)),
      twosided_(twosided),
      area_(shape ? shape->area() : 0.0),
      inv_area_(1.0 / area_) {
  if (!shape) throw std::invalid_argument("diffuse area light: no shape");
  if (!(area_ > 0.0) || !std::isfinite(area_))
    throw std::invalid_argument("diffuse area light: the shape has no area");
  analytic_ = std::move(shape);
}

void DiffuseAreaLight::set_alpha(const FloatTexture* alpha, const Vec2 uv[3]) {
  alpha_ = alpha_test(alpha);
  // pbrt-v4 (DiffuseAreaLight's constructor): a constant alpha of 0 makes an invisible light,
  // fully emissive for light sampling, which alone finds it (no MIS).
  const auto c = alpha_ ? alpha_->constant() : std::nullopt;
  invisible_ = c && *c == 0.0;
  if (invisible_) alpha_ = nullptr;
  if (alpha_ && !is_sphere_ && !analytic_ && !is_patch_) {
    if (!uv) throw std::invalid_argument("diffuse area light: a triangle's alpha needs its uvs");
    std::copy(uv, uv + 3, uv_);
  }
}

double DiffuseAreaLight::alpha_at(Vec3 p, Vec3 n) const {
  if (!alpha_) return 1.0;
  SurfaceInteraction at;  // p, n and uv of the point
  if (analytic_) {
    // The shape's own interaction at p, by a ray that meets it there (t = offset).
    const double d = analytic_->offset();
    at = analytic_->interaction(Ray{p + n * d, -n, 2.0 * d}, d);
  } else if (is_sphere_) {
    at.uv = sphere_uv(sphere_.shape, p);
  } else if (is_patch_) {
    // The patch parameters of p (Gauss–Newton, BilinearPatch::parameters_of), then its uv.
    at.uv = patch_.patch.texture_uv(patch_.patch.parameters_of(p));
  } else {
    // The barycentrics of p on the triangle's plane (prepare_triangle's gradients).
    const Vec3 d = p - triangle_.tri.p2;
    const double b0 = dot(d, triangle_.g0), b1 = dot(d, triangle_.g1);
    at.uv = uv_[0] * b0 + uv_[1] * b1 + uv_[2] * (1.0 - b0 - b1);
  }
  return alpha_weight(alpha_value(*alpha_, p, n, at.uv));
}

DiffuseAreaLight::DiffuseAreaLight(const PreparedPatch& patch, Rgb L, double scale, bool twosided)
    : is_sphere_(false),
      is_patch_(true),
      patch_(patch),
      Le_(checked_radiance(L, scale)),
      twosided_(twosided),
      area_(patch.area),
      inv_area_(1.0 / area_) {
  if (!(area_ > 0.0) || !std::isfinite(area_))
    throw std::invalid_argument("diffuse area light: the patch has no area");
}

std::optional<ShapeSample> DiffuseAreaLight::sample_solid_angle(Vec3 ref, Vec2 u, Vec3 ns) const {
  if (analytic_) return area_sample_as_solid_angle(analytic_->sample_area(u), ref);
  if (is_patch_) return patch_sample_solid_angle(patch_, ref, u, ns);
  if (is_sphere_) return sphere_sample_solid_angle(sphere_, ref, u);
  if (sampling_ == TriangleSampling::solid_angle)
    return triangle_sample_solid_angle(triangle_, ref, u);
  return area_sample_as_solid_angle(triangle_sample_area(triangle_, u), ref);
}

double DiffuseAreaLight::pdf_solid_angle(Vec3 ref, Vec3 p_on, Vec3 ns) const {
  if (is_patch_) return patch_pdf_solid_angle(patch_, ref, p_on, ns);
  if (is_sphere_) return sphere_pdf_solid_angle(sphere_, ref, p_on);
  if (sampling_ == TriangleSampling::solid_angle)
    return triangle_pdf_solid_angle(triangle_, ref, p_on);
  return area_density_as_solid_angle(area_, triangle_.normal_at({1.0 / 3.0, 1.0 / 3.0}), ref, p_on);
}

ShapeSample DiffuseAreaLight::sample_area(Vec2 u) const {
  if (analytic_) return analytic_->sample_area(u);
  if (is_patch_) return patch_sample_area(patch_, u);
  return is_sphere_ ? sphere_sample_area(sphere_.shape, u) : triangle_sample_area(triangle_, u);
}

double DiffuseAreaLight::pdf_area(Vec3 p) const {
  if (!is_patch_ || patch_.rectangle) return inv_area_;
  return patch_pdf_area(patch_, patch_.patch.parameters_of(p));
}

double DiffuseAreaLight::pdf_direction(Vec3 n, Vec3 w) const {
  const double c = dot(n, w);
  if (twosided_) return 0.5 * std::abs(c) * kInvPi;
  return c > 0.0 ? c * kInvPi : 0.0;
}

std::optional<LightLiSample> DiffuseAreaLight::sample_li(const LightSampleContext& ref,
                                                         Vec2 u) const {
  // Behind a one-sided light no sample can emit toward ref (emitted() below would say so).
  if (dot(ref.p - triangle_.tri.p0, emitting_side_) < 0.0) return std::nullopt;
  const std::optional<ShapeSample> s = sample_solid_angle(ref.p, u, ref.ns);
  if (!s || !(s->pdf > 0.0)) return std::nullopt;
  Vec3 wi = s->wi;
  double dist = s->distance;
  if (!(dist > 0.0)) {  // the sampler did not give them
    wi = s->p - ref.p;
    dist = length(wi);
    if (!(dist > 0.0)) return std::nullopt;
    wi = wi * (1.0 / dist);
  }
  Rgb L = emitted(s->n, -wi);
  if (L.is_black()) return std::nullopt;
  if (alpha_) [[unlikely]] {
    const double a = alpha_at(s->p, s->n);
    if (!(a > 0.0)) return std::nullopt;
    L = L * a;
  }
  LightLiSample ls;
  ls.wi = wi;
  // Offset toward the reference's side, so a shadow ray to p_light never reaches the light.
  ls.p_light = dot(s->n, wi) < 0.0 ? s->p + s->n * s->offset : s->p - s->n * s->offset;
  ls.n_light = s->n;
  ls.distance = dist;
  ls.radiance = L;
  ls.pdf_solid_angle = s->pdf;
  ls.pdf_emit_area = is_patch_ ? pdf_area(s->p) : inv_area_;
  ls.pdf_emit_direction = pdf_direction(s->n, -wi);
  ls.delta = invisible_;
  return ls;
}

double DiffuseAreaLight::pdf_li(const LightSampleContext& ref, Vec3 /*wi*/,
                                const SurfaceInteraction& on_light) const {
  // An analytic shape's normal varies over it (a cylinder): the hit's own.
  if (analytic_) return area_density_as_solid_angle(area_, on_light.ng, ref.p, on_light.p);
  return pdf_solid_angle(ref.p, on_light.p, ref.ns);
}

Rgb DiffuseAreaLight::radiance(const SurfaceInteraction& on_light, Vec3 w) const {
  return emitted(on_light.ng, w);
}

std::optional<LightLeSample> DiffuseAreaLight::sample_le(Vec2 u_position, Vec2 u_direction) const {
  const ShapeSample s = sample_area(u_position);
  Vec3 n_side = s.n;
  Vec2 ud = u_direction;
  if (twosided_) {  // the side with probability ½, u.x reused
    if (ud.x < 0.5) {
      ud.x = std::min(2.0 * ud.x, mc::one_minus_epsilon);
    } else {
      ud.x = std::min(2.0 * ud.x - 1.0, mc::one_minus_epsilon);
      n_side = -n_side;
    }
  }
  const Vec3 local = mc::square_to_cosine_hemisphere(ud);
  const Vec3 w = normalize(Frame::from_normal(n_side).to_world(local));
  LightLeSample le;
  le.ray = Ray{s.p + n_side * s.offset, w, kInfinity};
  le.n_light = s.n;
  le.radiance = Le_;
  if (alpha_) [[unlikely]] {
    const double a = alpha_at(s.p, s.n);
    if (!(a > 0.0)) return std::nullopt;
    le.radiance = le.radiance * a;
  }
  le.pdf_area = is_patch_ ? s.pdf : inv_area_;
  // An invisible light cannot be hit: bidirectional weights leave out the strategies that would
  // (pbrt-v4's LightType::DeltaPosition for it), as next-event estimation does (sample_li's
  // `delta`).
  le.delta_position = invisible_;
  le.pdf_direction = pdf_direction(s.n, w);
  if (!(le.pdf_direction > 0.0)) return std::nullopt;
  return le;
}

LightLePdf DiffuseAreaLight::pdf_le(const Ray& ray, Vec3 n_light) const {
  return {is_patch_ ? pdf_area(ray.o) : inv_area_, pdf_direction(n_light, normalize(ray.d))};
}

Rgb DiffuseAreaLight::power() const { return Le_ * (kPi * area_ * (twosided_ ? 2.0 : 1.0)); }

AreaEmission area_emission_params(const io::AreaLightDescription& light,
                                  const io::Diagnostics& diag) {
  if (light.type != "diffuse")
    throw io::ParseError(light.loc, "unknown area light type '" +
                                        io::quote_for_message(light.type) +
                                        "'; pbrt-v4 and Ruleta have 'diffuse'");
  AreaEmission e;
  e.L = spectrum_param(light.params, "L", "area light", diag, SpectrumType::illuminant)
            .value_or(Rgb(1.0));
  e.scale = light.params.get_float("scale", 1.0);
  e.twosided = light.params.get_bool("twosided", false);
  if (const io::Param* p = light.params.find("filename"))
    diag.not_supported(p->loc, "area light: image-textured emission is not supported");
  if (!(e.scale >= 0) || !std::isfinite(e.scale))
    throw io::ParseError(
        light.params.find("scale")->loc,
        "area light: 'scale' must be finite and not negative, got " + format_number(e.scale));
  const double power = light.params.get_float("power", -1.0);
  if (power > 0.0) {  // pbrt-v4: absent (−1), zero or negative means none
    if (!std::isfinite(power))
      throw io::ParseError(light.params.find("power")->loc, "area light: 'power' must be finite");
    e.power = power;
  }
  return e;
}

}  // namespace ruleta::render
