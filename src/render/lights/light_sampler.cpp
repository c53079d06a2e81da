#include "render/lights/light_sampler.h"

#include <algorithm>
#include <cmath>

namespace ruleta::render {

LightSampler::LightSampler(const std::vector<Light*>& lights, LightSelection selection)
    : selection_(selection) {
  lights_.reserve(lights.size());
  std::vector<double> weights;
  weights.reserve(lights.size());
  bool any = false;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    lights[i]->index = static_cast<int>(i);
    lights_.push_back(lights[i]);
    const double y = lights[i]->power().luminance();
    const double w = std::isfinite(y) && y > 0.0 ? y : 0.0;
    weights.push_back(w);
    any = any || w > 0.0;
  }
  if (selection_ == LightSelection::power && any)
    alias_ = std::make_unique<mc::AliasTable>(weights);
}

std::optional<SampledLight> LightSampler::sample(double u) const {
  if (lights_.empty()) return std::nullopt;
  if (selection_ == LightSelection::uniform) {
    const double n = static_cast<double>(lights_.size());
    const std::size_t i = std::min(static_cast<std::size_t>(u * n), lights_.size() - 1);
    return SampledLight{lights_[i], 1.0 / n};
  }
  if (!alias_) return std::nullopt;
  const mc::AliasTable::Pick s = alias_->pick(u);
  return SampledLight{lights_[s.index], s.pmf};
}

double LightSampler::pmf(const Light& light) const {
  const int i = light.index;
  if (i < 0 || static_cast<std::size_t>(i) >= lights_.size() || lights_[i] != &light) return 0.0;
  if (selection_ == LightSelection::uniform) return 1.0 / static_cast<double>(lights_.size());
  return alias_ ? alias_->pmf(static_cast<std::size_t>(i)) : 0.0;
}

}  // namespace ruleta::render
