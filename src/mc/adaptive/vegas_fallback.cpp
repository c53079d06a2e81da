#include "mc/adaptive/vegas_fallback.h"

#include <algorithm>
#include <cmath>

namespace ruleta::mc::vegas_detail {

double chi2_lower_5_percent(double nu) {
  constexpr double z = -1.6448536269514722;  // Φ⁻¹(0.05)
  const double a = 2.0 / (9.0 * std::max(nu, 1.0));
  const double c = 1.0 - a + z * std::sqrt(a);
  return std::max(nu, 1.0) * std::max(c * c * c, 1e-3);
}

bool adaptation_fails(const IterationEstimate& it) {
  if (!(it.plain_variance > 0.0) || !(it.standard_error > 0.0)) return false;
  const double per_evaluation =
      it.standard_error * it.standard_error * static_cast<double>(it.evaluations);
  const double nu = it.variance_dof;
  const double bound = std::isfinite(nu) ? nu / chi2_lower_5_percent(nu) : 1.0;
  return per_evaluation * bound >= it.plain_variance;
}

}  // namespace ruleta::mc::vegas_detail
