#include "render/lights/goniometric.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/factory_support.h"
#include "render/lights/infinite.h"

namespace ruleta::render {

std::vector<double> goniometric_y(const io::Image& image) {
  std::vector<double> y(static_cast<std::size_t>(image.width) * image.height);
  for (int j = 0; j < image.height; ++j)
    for (int i = 0; i < image.width; ++i) {
      const double v =
          (double(image.at(i, j, 0)) + double(image.at(i, j, 1)) + double(image.at(i, j, 2))) / 3.0;
      if (!std::isfinite(v))
        throw std::invalid_argument("goniometric light: the image has a non-finite pixel");
      y[static_cast<std::size_t>(j) * image.width + i] = std::max(0.0, v);
    }
  return y;
}

GoniometricLight::GoniometricLight(Vec3 position, const LightDirections& light_to_world, Rgb I,
                                   double scale, const io::Image& image)
    : PositionalLight(position),
      dirs_(light_to_world),
      I_(checked_emission(I * scale, "goniometric light: I·scale")),
      size_(image.width) {
  if (image.width <= 0 || image.width != image.height ||
      image.rgb.size() != 3u * image.width * image.height)
    throw std::invalid_argument("goniometric light: the image must be square (equal-area), not " +
                                std::to_string(image.width) + "x" + std::to_string(image.height));
  y_ = goniometric_y(image);
  double sum = 0.0;
  for (double v : y_) sum += v;
  mean_y_ = sum / double(y_.size());
  if (sum > 0.0) distribution_ = std::make_unique<mc::Distribution2D>(y_, size_, size_);
}

Vec3 GoniometricLight::to_image_frame(Vec3 w) const {
  const Vec3 l = dirs_.to_light(w);
  return {l.x, l.z, l.y};
}

Vec3 GoniometricLight::from_image_frame(Vec3 g) const { return dirs_.to_world({g.x, g.z, g.y}); }

double GoniometricLight::y_at(Vec3 g) const {
  const Vec2 uv = equal_area_sphere_to_square(g);
  const int i = std::clamp(int(uv.x * size_), 0, size_ - 1);
  const int j = std::clamp(int(uv.y * size_), 0, size_ - 1);
  return y_[static_cast<std::size_t>(j) * size_ + i];
}

Rgb GoniometricLight::intensity(Vec3 w) const { return I_ * y_at(to_image_frame(w)); }

std::optional<PositionalLight::DirectionSample> GoniometricLight::sample_direction(Vec2 u) const {
  if (!distribution_) return std::nullopt;
  const mc::Sample2D s = distribution_->sample(u);
  const Vec3 w = from_image_frame(equal_area_square_to_sphere(s.x));
  // The density of the direction itself, so that it is what direction_pdf says for it.
  const double pdf = direction_pdf(w);
  if (!(pdf > 0.0)) return std::nullopt;
  return DirectionSample{w, pdf};
}

double GoniometricLight::direction_pdf(Vec3 w) const {
  if (!distribution_) return 0.0;
  return distribution_->pdf(equal_area_sphere_to_square(to_image_frame(w))) / (4.0 * kPi) *
         dirs_.light_per_world(w);
}

Rgb GoniometricLight::power() const { return I_ * (4.0 * kPi * mean_y_); }

std::unique_ptr<Light> create_goniometric_light(const LightContext& ctx) {
  const Vec3 position = ctx.light_to_world.point({0, 0, 0});
  check_traceable(position, ctx.loc, "goniometric light: its position");
  const Rgb I = light_spectrum_param(ctx, "I", "goniometric light");
  const std::string file = ctx.params.get_filename("filename");
  if (file.empty())
    throw io::ParseError(ctx.loc,
                         "goniometric light: 'filename' (an equal-area image of its "
                         "intensity) is required");
  io::Image image;
  try {
    image = io::read_image(file);
  } catch (const io::ImageError& e) {
    throw io::ParseError(ctx.params.find("filename")->loc, e.what());
  }
  if (image.width != image.height)
    throw io::ParseError(ctx.params.find("filename")->loc,
                         "goniometric light: '" + io::quote_for_message(file) + "' is " +
                             std::to_string(image.width) + "x" + std::to_string(image.height) +
                             "; an equal-area image is square");
  const std::vector<double> y = goniometric_y(image);
  double mean = 0.0;
  for (double v : y) mean += v / double(y.size());
  const double scale = light_scale_param(ctx) * light_power_factor(ctx, 4.0 * kPi * mean);
  return std::make_unique<GoniometricLight>(position, light_directions(ctx, "goniometric light"), I,
                                            scale, image);
}

}  // namespace ruleta::render
