// CLI glue for the adaptive integrators of `ruleta integrate --method vegas|miser`
// (src/mc/adaptive/). integrate.cpp parses the flags into AdaptiveOptions and calls:
//
//   validate_adaptive_options(o);                         // UsageError naming the flag
//   mc::AdaptiveResult r = integrate_adaptive(expr, box, o);
//   json: ..., <adaptive_json_fields(r)>                  // "chi2_dof", "iterations", ...
//   if (auto w = adaptive_warning(r); !w.empty()) std::cerr << w << '\n';
//
// Flags: --samples (total evaluations, warm-up included), --iterations, --alpha, --beta,
// --warmup, --seed, --threads. Unset optional fields take the method's documented default
// (docs/adaptive.md); --alpha means the grid damping for vegas and the variance exponent of
// the allocation rule for miser; --iterations, --beta and --warmup apply to vegas only.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "cli/expression.h"
#include "mc/adaptive/adaptive_result.h"
#include "mc/box.h"

namespace ruleta::cli {

struct AdaptiveOptions {
  std::string method = "vegas";          // "vegas" (VEGAS+; classic VEGAS with --beta 0) | "miser"
  std::uint64_t samples = 1'000'000;     // total integrand evaluations, warm-up included
  std::optional<int> iterations;         // vegas
  std::optional<double> alpha;           // vegas: grid damping α ≥ 0; miser: allocation α ≥ 0
  std::optional<double> beta;            // vegas: stratification damping β ∈ [0, 1]
  std::optional<int> warmup;             // vegas: discarded iterations, in [0, iterations)
  std::optional<double> defensive;       // vegas: defensive (uniform) fraction λ ∈ [0, 1)
  std::optional<double> growth;          // vegas: size ratio of consecutive main iterations (> 0)
  bool no_fallback = false;              // vegas: turn the uniform fallback off (--no-fallback)
  std::uint64_t seed = 1;
  int threads = 0;                       // 0 = all hardware threads
};

// True for the method names this file handles ("vegas", "miser").
bool is_adaptive_method(std::string_view method);

// Throws UsageError (one line naming the flag) on an unknown method, a flag that does not
// apply to the method, or a value out of range (including too few --samples for the method).
void validate_adaptive_options(const AdaptiveOptions& options, std::size_t dim);

// Integrates `integrand` (variables x1..xd, see point_variables) over `box`. Each thread
// evaluates its own copy of the expression; the result depends only on the seed.
mc::AdaptiveResult integrate_adaptive(const Expression& integrand, const mc::Box& box,
                                      const AdaptiveOptions& options);

// The extra JSON members, without braces or surrounding commas, e.g.
//   "chi2_dof": 0.93, "chi2_q": 0.52, "iterations": 10, "warmup_iterations": 1, "suspect": false,
//   "uniform_fallback": false
// chi2_dof and chi2_q are null for miser (no iterations to compare).
std::string adaptive_json_fields(const mc::AdaptiveResult& result);

// A one-line warning when the iterations disagree (χ²/dof ≥ 2), else "".
std::string adaptive_warning(const mc::AdaptiveResult& result);

}  // namespace ruleta::cli
