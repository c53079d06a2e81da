// The two-technique MIS weight of the renderer (light sampling vs BSDF sampling), taken from
// the Monte Carlo layer: the very functions that weigh 1-D techniques in `ruleta integrate`.
#pragma once

#include <cmath>

#include "mc/mis.h"

namespace ruleta::render {

// Weight of the technique that drew the sample (density pf) against the other (pg), one
// sample each.
inline double mis_weight(const mc::mis::Heuristic& h, double pf, double pg) {
  if (h.kind == mc::mis::Kind::balance) return mc::mis::balance_heuristic(1, pf, 1, pg);
  return mc::mis::power_heuristic(h.parameter, 1, pf, 1, pg);
}

// w(pf, pg)/pf, the factor a sample of density pf is weighted by: for the balance heuristic
// 1/(pf + pg), for the power heuristic with β = 2 pf/(pf² + pg²) — one division where the
// weight and the quotient take two. pf > 0 and finite; other cases by the weight itself.
inline double mis_weight_over_pdf(const mc::mis::Heuristic& h, double pf, double pg) {
  if (std::isfinite(pg)) {
    if (h.kind == mc::mis::Kind::balance) return 1.0 / (pf + pg);
    if (h.parameter == 2.0) {
      const double s = pf * pf + pg * pg;
      if (std::isfinite(s) && s > 0.0) return pf / s;
    }
  }
  return mis_weight(h, pf, pg) / pf;
}

}  // namespace ruleta::render
