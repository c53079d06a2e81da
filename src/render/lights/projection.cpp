#include "render/lights/projection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/factory_support.h"

namespace ruleta::render {

namespace {
constexpr double kHither = 1e-3;

struct PlaneRect {
  double x0, x1, y0, y1;
};
PlaneRect plane_rect(int width, int height, double fov_degrees) {
  if (!(fov_degrees > 0.0 && fov_degrees < 180.0))
    throw std::invalid_argument("projection light: fov must lie in (0, 180) degrees");
  const double t = std::tan(0.5 * fov_degrees * kPi / 180.0);
  const double aspect = double(width) / double(height);
  if (aspect > 1.0) return {-aspect * t, aspect * t, -t, t};
  return {-t, t, -t / aspect, t / aspect};
}

// The solid angle seen from the origin of [x0, x1] × [y0, y1] on the plane z = 1.
double rect_solid_angle(double x0, double x1, double y0, double y1) {
  const auto f = [](double x, double y) { return std::atan(x * y / std::sqrt(1 + x * x + y * y)); };
  return f(x1, y1) - f(x0, y1) - f(x1, y0) + f(x0, y0);
}

Rgb image_pixel(const io::Image& image, int i, int j) {
  const Rgb c{image.at(i, j, 0), image.at(i, j, 1), image.at(i, j, 2)};
  if (!c.is_finite())
    throw std::invalid_argument("projection light: the image has a non-finite pixel");
  return {std::max(0.0, c.r), std::max(0.0, c.g), std::max(0.0, c.b)};
}

// Calls f(i, j, rgb, Ω_ij) for every pixel.
template <class F>
void for_each_pixel(const io::Image& image, const PlaneRect& r, F f) {
  const double dx = (r.x1 - r.x0) / image.width, dy = (r.y1 - r.y0) / image.height;
  for (int j = 0; j < image.height; ++j)
    for (int i = 0; i < image.width; ++i) {
      const double x = r.x0 + i * dx, y = r.y0 + j * dy;
      f(i, j, image_pixel(image, i, j), rect_solid_angle(x, x + dx, y, y + dy));
    }
}
}  // namespace

double projection_luminous_power(const io::Image& image, double fov_degrees) {
  double sum = 0.0;
  for_each_pixel(image, plane_rect(image.width, image.height, fov_degrees),
                 [&](int, int, Rgb c, double omega) { sum += c.luminance() * omega; });
  return sum;
}

ProjectionLight::ProjectionLight(Vec3 position, const LightDirections& light_to_world,
                                 const io::Image& image, double scale, double fov_degrees)
    : PositionalLight(position), dirs_(light_to_world), width_(image.width), height_(image.height) {
  if (width_ <= 0 || height_ <= 0 || image.rgb.size() != 3u * width_ * height_)
    throw std::invalid_argument("projection light: empty or inconsistent image");
  if (!(scale >= 0.0) || !std::isfinite(scale))
    throw std::invalid_argument("projection light: scale must be finite and non-negative");
  const PlaneRect r = plane_rect(width_, height_, fov_degrees);
  x0_ = r.x0, x1_ = r.x1, y0_ = r.y0, y1_ = r.y1;
  pixels_.resize(static_cast<std::size_t>(width_) * height_);
  std::vector<double> weights(pixels_.size());
  const double pixel_area = (x1_ - x0_) * (y1_ - y0_) / (double(width_) * height_);
  bool any = false;
  for_each_pixel(image, r, [&](int i, int j, Rgb c, double omega) {
    const std::size_t k = static_cast<std::size_t>(j) * width_ + i;
    pixels_[k] = c * scale;
    power_ += pixels_[k] * omega;
    // The luminance times the pixel's mean cos³θ: p(u, v) ∝ I Ω per pixel.
    weights[k] = pixels_[k].luminance() * omega / pixel_area;
    any = any || weights[k] > 0.0;
  });
  if (any) distribution_ = std::make_unique<mc::Distribution2D>(weights, width_, height_);
}

Vec3 ProjectionLight::to_projection(Vec3 w) const {
  const Vec3 l = dirs_.to_light(w);
  return {l.x, -l.y, l.z};
}

Vec3 ProjectionLight::from_projection(Vec3 p) const { return dirs_.to_world({p.x, -p.y, p.z}); }

std::optional<Vec2> ProjectionLight::to_uv(Vec3 p) const {
  if (p.z < kHither) return std::nullopt;
  const double x = p.x / p.z, y = p.y / p.z;
  if (!(x >= x0_ && x <= x1_ && y >= y0_ && y <= y1_)) return std::nullopt;
  return Vec2{(x - x0_) / (x1_ - x0_), (y - y0_) / (y1_ - y0_)};
}

Rgb ProjectionLight::pixel(Vec2 uv) const {
  const int i = std::clamp(int(uv.x * width_), 0, width_ - 1);
  const int j = std::clamp(int(uv.y * height_), 0, height_ - 1);
  return pixels_[static_cast<std::size_t>(j) * width_ + i];
}

Rgb ProjectionLight::intensity(Vec3 w) const {
  const auto uv = to_uv(to_projection(w));
  return uv ? pixel(*uv) : Rgb{};
}

std::optional<PositionalLight::DirectionSample> ProjectionLight::sample_direction(Vec2 u) const {
  if (!distribution_) return std::nullopt;
  const mc::Sample2D s = distribution_->sample(u);
  const Vec3 p{x0_ + s.x.x * (x1_ - x0_), y0_ + s.x.y * (y1_ - y0_), 1.0};
  const Vec3 w = from_projection(p);
  const double pdf = direction_pdf(w);
  if (!(pdf > 0.0)) return std::nullopt;
  return DirectionSample{w, pdf};
}

double ProjectionLight::direction_pdf(Vec3 w) const {
  if (!distribution_) return 0.0;
  const Vec3 p = to_projection(w);
  const auto uv = to_uv(p);
  if (!uv) return 0.0;
  const double area = (x1_ - x0_) * (y1_ - y0_);
  return distribution_->pdf(*uv) / (area * p.z * p.z * p.z) * dirs_.light_per_world(w);
}

Rgb ProjectionLight::power() const { return power_; }

std::unique_ptr<Light> create_projection_light(const LightContext& ctx) {
  const Vec3 position = ctx.light_to_world.point({0, 0, 0});
  check_traceable(position, ctx.loc, "projection light: its position");
  const double fov = ctx.params.get_float("fov", 90.0);
  if (!(fov > 0.0 && fov < 180.0))
    throw io::ParseError(
        ctx.params.find("fov")->loc,
        "projection light: 'fov' must lie in (0, 180) degrees, got " + format_number(fov));
  const std::string file = ctx.params.get_filename("filename");
  if (file.empty())
    throw io::ParseError(ctx.loc,
                         "projection light: 'filename' (the image it projects) is "
                         "required");
  io::Image image;
  try {
    image = io::read_image(file);
  } catch (const io::ImageError& e) {
    throw io::ParseError(ctx.params.find("filename")->loc, e.what());
  }
  const double scale =
      light_scale_param(ctx) * light_power_factor(ctx, projection_luminous_power(image, fov));
  return std::make_unique<ProjectionLight>(position, light_directions(ctx, "projection light"),
                                           image, scale, fov);
}

}  // namespace ruleta::render
