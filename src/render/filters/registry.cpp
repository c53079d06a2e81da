// The pixel filters by name, with pbrt-v4's parameters and defaults.
#include "render/filters/filter_factory.h"

namespace ruleta::render {

namespace {

Vec2 radius_params(const FilterContext& ctx, double fallback) {
  return {ctx.params.get_float("xradius", fallback), ctx.params.get_float("yradius", fallback)};
}

Filter create_box_filter(const FilterContext& ctx) { return Filter::box(radius_params(ctx, 0.5)); }
Filter create_triangle_filter(const FilterContext& ctx) {
  return Filter::triangle(radius_params(ctx, 2.0));
}
Filter create_gaussian_filter(const FilterContext& ctx) {
  return Filter::gaussian(radius_params(ctx, 1.5), ctx.params.get_float("sigma", 0.5));
}

}  // namespace

const PluginRegistry<FilterFactory>& filter_registry() {
  static const PluginRegistry<FilterFactory> registry(
      "filter",
      {
          {"box", create_box_filter, "constant over [-r, r]^2 (xradius, yradius: 0.5)"},
          {"triangle", create_triangle_filter, "tent (xradius, yradius: 2)"},
          {"gaussian", create_gaussian_filter,
           "truncated Gaussian (xradius, yradius: 1.5, sigma: 0.5)"},
      },
      {"mitchell", "sinc"});
  return registry;
}

}  // namespace ruleta::render
