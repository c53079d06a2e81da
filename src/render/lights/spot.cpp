#include "render/lights/spot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mc/warps.h"
#include "render/factory_support.h"

namespace ruleta::render {

namespace {
double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
// The t ∈ [0, 1] at which the normalised smoothstep CDF 2t³ − t⁴ equals u: Newton's method
// from the bisection bracket, which the increasing CDF keeps valid.
double invert_smoothstep_cdf(double u) {
  double lo = 0.0, hi = 1.0, t = std::cbrt(0.5 * u);
  for (int i = 0; i < 60; ++i) {
    const double f = t * t * t * (2.0 - t) - u;
    if (f > 0.0)
      hi = t;
    else
      lo = t;
    const double df = t * t * (6.0 - 4.0 * t);
    double next = df > 0.0 ? t - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) < 1e-15) return next;
    t = next;
  }
  return t;
}
}  // namespace

SpotLight::SpotLight(Vec3 position, Vec3 axis, Rgb I, double scale, double coneangle,
                     double conedelta)
    : PositionalLight(position),
      frame_(Frame::from_normal(normalize(axis))),
      I_(checked_emission(I * scale, "spot light: I·scale")) {
  if (!(length_squared(frame_.n) > 0.5) || !std::isfinite(frame_.n.x + frame_.n.y + frame_.n.z))
    throw std::invalid_argument("spot light: 'from' and 'to' must differ");
  if (!(coneangle > 0.0 && coneangle <= 180.0))
    throw std::invalid_argument("spot light: coneangle must lie in (0, 180] degrees");
  if (!(conedelta >= 0.0 && conedelta <= coneangle))
    throw std::invalid_argument("spot light: conedeltaangle must lie in [0, coneangle]");
  cos_end_ = std::cos(coneangle * kPi / 180.0);
  cos_start_ = std::cos((coneangle - conedelta) * kPi / 180.0);
}

double SpotLight::falloff(double c) const {
  if (cos_start_ == cos_end_) return c < cos_end_ ? 0.0 : 1.0;
  return smoothstep((c - cos_end_) / (cos_start_ - cos_end_));
}

double SpotLight::falloff_integral() const {
  return 2.0 * kPi * ((1.0 - cos_start_) + 0.5 * (cos_start_ - cos_end_));
}

Rgb SpotLight::intensity(Vec3 w) const { return I_ * falloff(dot(w, frame_.n)); }

std::optional<PositionalLight::DirectionSample> SpotLight::sample_direction(Vec2 u) const {
  const double inner = 1.0 - cos_start_, ring = 0.5 * (cos_start_ - cos_end_);
  const double p_inner = inner / (inner + ring);
  Vec3 wl;
  if (u.x < p_inner || ring <= 0.0) {
    const double ux = std::min(u.x / p_inner, mc::one_minus_epsilon);
    wl = mc::square_to_uniform_cone({ux, u.y}, cos_start_);
  } else {
    const double ux = std::min((u.x - p_inner) / (1.0 - p_inner), mc::one_minus_epsilon);
    const double c = cos_end_ + invert_smoothstep_cdf(ux) * (cos_start_ - cos_end_);
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c)), phi = 2.0 * kPi * u.y;
    wl = {s * std::cos(phi), s * std::sin(phi), c};
  }
  const Vec3 w = normalize(frame_.to_world(wl));
  const double pdf = direction_pdf(w);
  if (!(pdf > 0.0)) return std::nullopt;
  return DirectionSample{w, pdf};
}

double SpotLight::direction_pdf(Vec3 w) const {
  return falloff(dot(w, frame_.n)) / falloff_integral();
}

Rgb SpotLight::power() const { return I_ * falloff_integral(); }

std::unique_ptr<Light> create_spot_light(const LightContext& ctx) {
  const auto from = ctx.params.get_point3("from", {0, 0, 0});
  const auto to = ctx.params.get_point3("to", {0, 0, 1});
  const Vec3 position = ctx.light_to_world.point({from[0], from[1], from[2]});
  check_traceable(position, ctx.loc, "spot light: its position");
  const Vec3 axis = ctx.light_to_world.vector({to[0] - from[0], to[1] - from[1], to[2] - from[2]});
  const double coneangle = ctx.params.get_float("coneangle", 30.0);
  const double conedelta = ctx.params.get_float("conedeltaangle", 5.0);
  if (!(coneangle > 0.0 && coneangle <= 180.0))
    throw io::ParseError(
        ctx.params.find("coneangle")->loc,
        "spot light: 'coneangle' must lie in (0, 180] degrees, got " + format_number(coneangle));
  if (!(conedelta >= 0.0 && conedelta <= coneangle))
    throw io::ParseError(
        ctx.params.find("conedeltaangle")->loc,
        "spot light: 'conedeltaangle' must lie in [0, coneangle], got " + format_number(conedelta));
  const Rgb I = light_spectrum_param(ctx, "I", "spot light");
  const double cos_end = std::cos(coneangle * kPi / 180.0);
  const double cos_start = std::cos((coneangle - conedelta) * kPi / 180.0);
  const double k_e = 2.0 * kPi * ((1.0 - cos_start) + 0.5 * (cos_start - cos_end));
  const double scale = light_scale_param(ctx) * light_power_factor(ctx, k_e);
  return std::make_unique<SpotLight>(position, axis, I, scale, coneangle, conedelta);
}

}  // namespace ruleta::render
