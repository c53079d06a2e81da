#include "cli/heavy_tail_warning.h"

#include <algorithm>
#include <cstdio>

#include "mc/pareto_tail.h"

namespace ruleta::cli {

std::string heavy_tail_warning(std::span<const double> shapes, const std::string& values,
                               const std::string& advice) {
  std::size_t heavy = 0;
  double worst = 0.0;
  for (double k : shapes)
    if (k >= mc::heavy_tail_shape) worst = heavy++ ? std::max(worst, k) : k;
  if (heavy == 0) return "";
  const bool several = shapes.size() > 1;
  char buf[200];
  std::snprintf(
      buf, sizeof buf,
      "(Pareto shape k %s %.2f ≥ %.2g; k ≥ 0.5: no finite variance, k ≥ 1: no finite mean)",
      several ? "up to" : "=", worst, mc::heavy_tail_shape);
  const std::string where =
      several ? " at " + std::to_string(heavy) + " of " + std::to_string(shapes.size()) + " points"
              : "";
  return "warning: the largest values of " + values + " have a heavy tail" + where + " " + buf +
         ": the standard error is not to be trusted; " + advice;
}

}  // namespace ruleta::cli
