#include "cli/integrate_adaptive.h"
#include "cli/integrate_support.h"

#include <cmath>
#include <cstdio>
#include <span>
#include <stdexcept>

#include "cli/command.h"
#include "mc/adaptive/miser.h"
#include "mc/adaptive/vegas.h"

namespace ruleta::cli {

namespace {

mc::VegasOptions vegas_options(const AdaptiveOptions& o) {
  mc::VegasOptions v;
  v.evaluations = o.samples;
  if (o.iterations) v.iterations = *o.iterations;
  if (o.alpha) v.alpha = *o.alpha;
  if (o.beta) v.beta = *o.beta;
  if (o.warmup) v.warmup = *o.warmup;
  if (o.defensive) v.defensive = *o.defensive;
  if (o.growth) v.growth = *o.growth;
  v.fallback = !o.no_fallback;
  // Unset --iterations / --warmup stay automatic (mc::vegas_detail::resolve_schedule); with
  // --iterations alone the automatic warm-up keeps at least one iteration.
  v.seed = o.seed;
  v.threads = o.threads;
  return v;
}

mc::MiserOptions miser_options(const AdaptiveOptions& o) {
  mc::MiserOptions m;
  m.evaluations = o.samples;
  if (o.alpha) m.alpha = *o.alpha;
  m.seed = o.seed;
  m.threads = o.threads;
  return m;
}

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace

bool is_adaptive_method(std::string_view method) { return method == "vegas" || method == "miser"; }

void validate_adaptive_options(const AdaptiveOptions& o, std::size_t dim) {
  if (!is_adaptive_method(o.method))
    throw UsageError("--method: unknown adaptive method '" + o.method + "' (expected vegas or miser)");
  if (o.threads < 0) throw UsageError("--threads must be >= 0 (0 = all hardware threads)");
  if (o.alpha && !(*o.alpha >= 0.0 && std::isfinite(*o.alpha)))
    throw UsageError("--alpha must be a finite number >= 0 (got " + number(*o.alpha) + ")");
  if (o.method == "miser") {
    if (o.iterations) throw UsageError("--iterations applies to --method vegas only");
    if (o.beta) throw UsageError("--beta applies to --method vegas only");
    if (o.warmup) throw UsageError("--warmup applies to --method vegas only");
    if (o.defensive) throw UsageError("--defensive applies to --method vegas only");
    if (o.growth) throw UsageError("--growth applies to --method vegas only");
    if (o.no_fallback) throw UsageError("--no-fallback applies to --method vegas only");
  }
  if (o.iterations && *o.iterations < 1)
    throw UsageError("--iterations must be at least 1 (got " + std::to_string(*o.iterations) + ")");
  if (o.beta && !(*o.beta >= 0.0 && *o.beta <= 1.0))
    throw UsageError("--beta must be in [0, 1] (got " + number(*o.beta) + ")");
  if (o.defensive && !(*o.defensive >= 0.0 && *o.defensive < 1.0))
    throw UsageError("--defensive must be in [0, 1) (got " + number(*o.defensive) + ")");
  if (o.growth && !(*o.growth > 0.0 && std::isfinite(*o.growth)))
    throw UsageError("--growth must be a finite number > 0 (got " + number(*o.growth) + ")");
  if (o.warmup && *o.warmup < 0)
    throw UsageError("--warmup must be >= 0 (got " + std::to_string(*o.warmup) + ")");
  // The remaining checks (warm-up < iterations, enough samples per iteration / hypercube)
  // are the integrators' own; their messages are re-issued as usage errors naming the flags.
  const mc::Box box(dim);
  try {
    if (o.method == "vegas") {
      const mc::VegasOptions v = mc::vegas_detail::resolve_schedule(vegas_options(o), dim);
      if (v.warmup >= v.iterations)
        throw UsageError("--warmup (" + std::to_string(v.warmup) + ") must be less than --iterations (" +
                         std::to_string(v.iterations) + ")");
      (void)mc::vegas_detail::plan(v, dim);
    } else {
      if (o.samples < 2) throw UsageError("--samples must be at least 2 for miser (got " + std::to_string(o.samples) + ")");
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--samples/--iterations: ") + e.what());
  }
}

mc::AdaptiveResult integrate_adaptive(const Expression& integrand, const mc::Box& box,
                                      const AdaptiveOptions& o) {
  validate_adaptive_options(o, box.dim());
  ThreadLocalExpression local(integrand, resolve_threads(o.threads));
  const std::size_t d = box.dim();
  // Batched: one thread-local lookup per block of points, not per point.
  auto f = [&local, d](std::span<const double> xs, std::span<double> values) {
    Expression& e = local.local();
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = e(xs.subspan(i * d, d));
  };
  try {
    if (o.method == "vegas") return mc::vegas(f, box, vegas_options(o));
    return mc::miser(f, box, miser_options(o));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

std::string adaptive_json_fields(const mc::AdaptiveResult& r) {
  return "\"chi2_dof\": " + number(r.chi2_dof) + ", \"chi2_q\": " + number(r.chi2_q) + ", \"iterations\": " + std::to_string(r.iterations) +
         ", \"warmup_iterations\": " + std::to_string(r.warmup_iterations) +
         ", \"suspect\": " + (r.suspect ? "true" : "false") +
         ", \"uniform_fallback\": " + (r.uniform_fallback ? "true" : "false");
}

std::string adaptive_warning(const mc::AdaptiveResult& r) {
  if (!r.suspect) return "";
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "warning: iterations disagree (chi2/dof = %.3g >= %.3g, Q = %.2g): the standard error "
                "(widened by sqrt(chi2/dof)) is not to be trusted; raise --samples or --warmup",
                r.chi2_dof, mc::chi2_dof_warning, r.chi2_q);
  return buf;
}

}  // namespace ruleta::cli
