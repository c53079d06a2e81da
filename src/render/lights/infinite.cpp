#include "render/lights/infinite.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mc/warps.h"

namespace ruleta::render {

// Clarberg's map: (a, b) = 2u − 1; the signed distance d = 1 − |a| − |b| to the diamond
// |a| + |b| = 1 splits the square into the upper hemisphere (inside, d ≥ 0) and the lower one
// (the four corners); r = 1 − |d| is the ring, z = ±(1 − r²), and along the ring the angle
// φ ∈ [0, π/2] of the quadrant is ((|b| − |a|)/r + 1)·π/4. Area-preserving: dω = 4π du dv.
Vec3 equal_area_square_to_sphere(Vec2 u) {
  const double a = 2.0 * u.x - 1.0, b = 2.0 * u.y - 1.0;
  const double ap = std::abs(a), bp = std::abs(b);
  const double d = 1.0 - (ap + bp);
  const double r = 1.0 - std::abs(d);
  const double phi = (r == 0.0 ? 1.0 : (bp - ap) / r + 1.0) * kPi / 4.0;
  const double z = std::copysign(1.0 - r * r, d);
  const double s = r * std::sqrt(std::max(0.0, 2.0 - r * r));
  return {std::copysign(std::cos(phi) * s, a), std::copysign(std::sin(phi) * s, b), z};
}

// The inverse: r = √(1 − |z|), φ = atan2(|y|, |x|); inside the diamond |a| + |b| = r, in the
// corners |a| + |b| = 2 − r; and |b| − |a| = r (4φ/π − 1) in both.
Vec2 equal_area_sphere_to_square(Vec3 w) {
  const double r = std::sqrt(std::max(0.0, 1.0 - std::abs(w.z)));
  const double phi = std::atan2(std::abs(w.y), std::abs(w.x));
  const double diff = r * (4.0 * phi / kPi - 1.0);  // |b| − |a|
  const double sum = w.z >= 0.0 ? r : 2.0 - r;      // |a| + |b|
  const double ap = 0.5 * (sum - diff), bp = 0.5 * (sum + diff);
  const double a = std::copysign(ap, w.x), b = std::copysign(bp, w.y);
  return {std::clamp(0.5 * (a + 1.0), 0.0, 1.0), std::clamp(0.5 * (b + 1.0), 0.0, 1.0)};
}

InfiniteLight::InfiniteLight(Rgb L, double scale, Frame light_to_world)
    : mapping_(Mapping::constant), L_(L * scale), frame_(light_to_world) {
  if (!L_.is_finite() || L_.r < 0 || L_.g < 0 || L_.b < 0)
    throw std::invalid_argument("infinite light: L·scale must be finite and non-negative");
  integral_ = L_ * (4.0 * kPi);
}

InfiniteLight::InfiniteLight(const io::Image& image, double scale, Frame light_to_world)
    : L_(), width_(image.width), height_(image.height), frame_(light_to_world) {
  if (width_ <= 0 || height_ <= 0 || image.rgb.size() != 3u * width_ * height_)
    throw std::invalid_argument("infinite light: empty or inconsistent image");
  if (width_ == 2 * height_)
    mapping_ = Mapping::lat_long;
  else if (width_ == height_)
    mapping_ = Mapping::equal_area;
  else
    throw std::invalid_argument(
        "infinite light: the map must be 2:1 (lat-long) or 1:1 (equal-area), not " +
        std::to_string(width_) + "x" + std::to_string(height_));
  if (!std::isfinite(scale) || scale < 0) throw std::invalid_argument("infinite light: bad scale");
  pixels_.resize(static_cast<std::size_t>(width_) * height_);
  std::vector<double> weights(pixels_.size());
  integral_ = Rgb{};
  const double pixel_area = 1.0 / (static_cast<double>(width_) * height_);  // in (u, v)
  bool any = false;
  for (int y = 0; y < height_; ++y) {
    // Solid angle per unit (u, v) area at the row: 2π² sin θ (lat-long) or 4π (equal-area).
    double jac = 4.0 * kPi;
    if (mapping_ == Mapping::lat_long) {
      // Exact row solid angle 2π (cos θ0 − cos θ1)/w per pixel, as a Jacobian per (u,v) area.
      const double t0 = kPi * y / height_, t1 = kPi * (y + 1) / height_;
      jac = 2.0 * kPi * (std::cos(t0) - std::cos(t1)) / (1.0 / height_);
    }
    for (int x = 0; x < width_; ++x) {
      Rgb c{std::max(0.0f, image.at(x, y, 0)), std::max(0.0f, image.at(x, y, 1)),
            std::max(0.0f, image.at(x, y, 2))};
      if (!c.is_finite())
        throw std::invalid_argument("infinite light: non-finite pixel in the map");
      c *= scale;
      const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
      pixels_[i] = c;
      integral_ += c * (jac * pixel_area);
      const double sin_center =
          mapping_ == Mapping::lat_long ? std::sin(kPi * (y + 0.5) / height_) : 1.0;
      weights[i] = c.luminance() * sin_center;
      any = any || weights[i] > 0.0;
    }
  }
  if (any) distribution_ = std::make_unique<mc::Distribution2D>(weights, width_, height_);
}

void InfiniteLight::preprocess(Vec3 scene_center, double scene_radius) {
  center_ = scene_center;
  radius_ = scene_radius;
}

Vec2 InfiniteLight::to_square(Vec3 wl) const {
  if (mapping_ == Mapping::equal_area) return equal_area_sphere_to_square(wl);
  double phi = std::atan2(wl.y, wl.x);
  if (phi < 0.0) phi += 2.0 * kPi;
  const double theta = std::acos(std::clamp(wl.z, -1.0, 1.0));
  return {phi / (2.0 * kPi), theta / kPi};
}

Rgb InfiniteLight::pixel(Vec2 uv) const {
  const int x = std::clamp(static_cast<int>(uv.x * width_), 0, width_ - 1);
  const int y = std::clamp(static_cast<int>(uv.y * height_), 0, height_ - 1);
  return pixels_[static_cast<std::size_t>(y) * width_ + x];
}

Rgb InfiniteLight::radiance_from(Vec3 w) const {
  if (mapping_ == Mapping::constant) return L_;
  return pixel(to_square(frame_.to_local(w)));
}

double InfiniteLight::pdf_direction(Vec3 w) const {
  if (mapping_ == Mapping::constant) return mc::uniform_sphere_pdf_solid_angle(w);
  if (!distribution_) return 0.0;
  const Vec3 wl = frame_.to_local(w);
  const Vec2 uv = to_square(wl);
  const double p = distribution_->pdf(uv);
  if (mapping_ == Mapping::equal_area) return p / (4.0 * kPi);
  const double sin_theta = std::sqrt(wl.x * wl.x + wl.y * wl.y);
  return sin_theta > 0.0 ? p / (2.0 * kPi * kPi * sin_theta) : 0.0;
}

std::optional<InfiniteLight::DirectionSample> InfiniteLight::sample_direction(Vec2 u) const {
  if (mapping_ == Mapping::constant) {
    const Vec3 w = mc::square_to_uniform_sphere(u);
    return DirectionSample{frame_.to_world(w), mc::uniform_sphere_pdf_solid_angle(w)};
  }
  if (!distribution_) return std::nullopt;
  const mc::Sample2D s = distribution_->sample(u);
  if (mapping_ == Mapping::equal_area) {
    return DirectionSample{normalize(frame_.to_world(equal_area_square_to_sphere(s.x))),
                           s.pdf / (4.0 * kPi)};
  }
  const double theta = kPi * s.x.y, phi = 2.0 * kPi * s.x.x;
  const double sin_theta = std::sin(theta);
  if (!(sin_theta > 0.0)) return std::nullopt;
  const Vec3 wl{sin_theta * std::cos(phi), sin_theta * std::sin(phi), std::cos(theta)};
  // The pdf from the direction itself, so it is what pdf_direction says for it.
  const Vec3 w = normalize(frame_.to_world(wl));
  const double pdf = pdf_direction(w);
  if (!(pdf > 0.0)) return std::nullopt;
  return DirectionSample{w, pdf};
}

std::optional<LightLiSample> InfiniteLight::sample_li(const LightSampleContext& ref, Vec2 u) const {
  const auto d = sample_direction(u);
  if (!d) return std::nullopt;
  LightLiSample ls;
  ls.wi = d->w;
  ls.p_light = ref.p + d->w * (2.0 * std::max(radius_, length(ref.p - center_) + radius_));
  ls.distance = kInfinity;
  ls.radiance = radiance_from(d->w);
  ls.pdf_solid_angle = d->pdf;
  ls.pdf_emit_area = radius_ > 0.0 ? 1.0 / (kPi * radius_ * radius_) : 0.0;
  ls.pdf_emit_direction = d->pdf;
  if (ls.radiance.is_black()) return std::nullopt;
  return ls;
}

Rgb InfiniteLight::escaped_radiance(const Ray& ray) const {
  return radiance_from(normalize(ray.d));
}

double InfiniteLight::pdf_li_escaped(const LightSampleContext&, Vec3 wi) const {
  return pdf_direction(normalize(wi));
}

std::optional<LightLeSample> InfiniteLight::sample_le(Vec2 u_position, Vec2 u_direction) const {
  if (!(radius_ > 0.0)) return std::nullopt;
  const auto d = sample_direction(u_direction);
  if (!d) return std::nullopt;
  const Frame f = Frame::from_normal(d->w);
  const Vec2 disk = mc::square_to_uniform_disk_concentric(u_position);
  LightLeSample le;
  le.ray = Ray{center_ + (d->w + f.s * disk.x + f.t * disk.y) * radius_, -d->w, kInfinity};
  le.radiance = radiance_from(d->w);
  le.pdf_area = 1.0 / (kPi * radius_ * radius_);
  le.pdf_direction = d->pdf;
  return le;
}

LightLePdf InfiniteLight::pdf_le(const Ray& ray, Vec3) const {
  return {radius_ > 0.0 ? 1.0 / (kPi * radius_ * radius_) : 0.0, pdf_direction(-normalize(ray.d))};
}

Rgb InfiniteLight::power() const { return integral_ * (kPi * radius_ * radius_); }

double map_illuminance_normalisation(const io::Image& image) {
  const int w = image.width, h = image.height;
  const bool lat_long = w == 2 * h;
  double sum = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Vec3 d;
      double omega = 4.0 * kPi / (double(w) * h);  // an equal-area pixel
      if (lat_long) {
        const double theta = kPi * (y + 0.5) / h, phi = 2.0 * kPi * (x + 0.5) / w;
        d = {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
        omega = 2.0 * kPi * (std::cos(kPi * y / h) - std::cos(kPi * (y + 1) / h)) / w;
      } else {
        d = equal_area_square_to_sphere({(x + 0.5) / w, (y + 0.5) / h});
      }
      if (d.z <= 0.0) continue;
      const Rgb c{std::max(0.0f, image.at(x, y, 0)), std::max(0.0f, image.at(x, y, 1)),
                  std::max(0.0f, image.at(x, y, 2))};
      sum += c.luminance() * d.z * omega;
    }
  return 0.5 * sum;  // pbrt-v4's weight per pixel, 2π/(w h), is half the pixel's solid angle
}

std::unique_ptr<Light> create_infinite_light(const LightContext& ctx) {
  const Transform& t = ctx.light_to_world;
  const Frame frame{normalize(t.vector({1, 0, 0})), normalize(t.vector({0, 1, 0})),
                    normalize(t.vector({0, 0, 1}))};
  if (const io::Param* p = ctx.params.find("portal"))
    ctx.diag.not_supported(p->loc,
                           "infinite light: 'portal' is not supported; the whole sky "
                           "emits (pbrt-v4 lets light in through the portal only)");
  const std::string file = ctx.params.get_filename("filename");
  if (file.empty()) {
    const Rgb L = light_spectrum_param(ctx, "L", "infinite light");
    // The illuminance of a unit constant sky on an upward-facing patch is π.
    const double scale = light_scale_param(ctx) * light_illuminance_factor(ctx, kPi);
    return std::make_unique<InfiniteLight>(L, scale, frame);
  }
  if (const io::Param* p = ctx.params.find("L"))
    throw io::ParseError(p->loc, "infinite light: give either 'L' or 'filename', not both");
  io::Image image;
  try {
    image = io::read_image(file);
  } catch (const io::ImageError& e) {
    throw io::ParseError(ctx.loc, e.what());
  }
  const double k_e = ctx.params.has("illuminance") ? map_illuminance_normalisation(image) : 1.0;
  const double scale = light_scale_param(ctx) * light_illuminance_factor(ctx, k_e);
  return std::make_unique<InfiniteLight>(image, scale, frame);
}

}  // namespace ruleta::render
