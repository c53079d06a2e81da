// The one warning `integrate` and `solve` print when the sample values are too heavy-tailed for
// their error bar: a Pareto shape k̂ ≥ mc::heavy_tail_shape (0.7, PSIS's threshold;
// mc/pareto_tail.h, docs/estimators.md "Heavy tails").
#pragma once

#include <span>
#include <string>

namespace ruleta::cli {

// `shapes`: k̂ of each estimate (one for integrate, one per point for solve); `values`: what was
// sampled ("the integrand", "f/p", "the walks' scores"); `advice`: what to do about it. Returns
// "" when no k̂ reaches the threshold, else one line:
//   warning: the largest values of the integrand have a heavy tail (Pareto shape k = 1.15 ≥ 0.7;
//   k ≥ 0.5: no finite variance, k ≥ 1: no finite mean): the standard error is not to be
//   trusted; <advice>
// with "at H of P points" and "k up to" when there are several estimates.
std::string heavy_tail_warning(std::span<const double> shapes, const std::string& values,
                               const std::string& advice);

}  // namespace ruleta::cli
