#include "render/filters/filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ruleta::render {

namespace {
double gaussian_1d(double x, double sigma, double r) {
  return std::max(0.0,
                  std::exp(-x * x / (2 * sigma * sigma)) - std::exp(-r * r / (2 * sigma * sigma)));
}
std::shared_ptr<const mc::Distribution1D> gaussian_table(double r, double sigma) {
  const int n = 256;
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = gaussian_1d(-r + 2 * r * (i + 0.5) / n, sigma, r);
  return std::make_shared<const mc::Distribution1D>(std::move(v), -r, r);
}
void check_radius(Vec2 r) {
  if (!(r.x > 0.0 && r.y > 0.0 && std::isfinite(r.x) && std::isfinite(r.y)))
    throw std::invalid_argument("filter radius must be positive");
}
}  // namespace

Filter Filter::box(Vec2 radius) {
  check_radius(radius);
  return Filter(Kind::box, radius);
}
Filter Filter::triangle(Vec2 radius) {
  check_radius(radius);
  return Filter(Kind::triangle, radius);
}
Filter Filter::gaussian(Vec2 radius, double sigma) {
  check_radius(radius);
  if (!(sigma > 0.0)) throw std::invalid_argument("gaussian filter: sigma must be positive");
  Filter f(Kind::gaussian, radius);
  f.sigma_ = sigma;
  f.gx_ = gaussian_table(radius.x, sigma);
  f.gy_ = gaussian_table(radius.y, sigma);
  return f;
}

double Filter::pdf_axis(int axis, double d) const {
  const double r = axis == 0 ? radius_.x : radius_.y;
  if (std::abs(d) > r) return 0.0;
  switch (kind_) {
    case Kind::box:
      return 1.0 / (2 * r);
    case Kind::triangle:
      return (1 - std::abs(d) / r) / r;
    case Kind::gaussian:
      return (axis == 0 ? gx_ : gy_)->pdf(d);
  }
  return 0.0;
}

}  // namespace ruleta::render
