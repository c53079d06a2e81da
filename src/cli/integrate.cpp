// ruleta integrate EXPR: a Monte Carlo estimate of ∫_box EXPR dx with its standard error.
//
//   ruleta integrate "exp(-x^2)" --method importance --pdf "exp(-x)/(1-exp(-1))"
//       --inverse-cdf "-log(1-u*(1-exp(-1)))"
//
// Methods: crude (default), stratified, lhs, importance, mis, control, roulette, halton,
// sobol. EXPR is a muparser expression in x (d = 1) or x1 … xD (x is x1). Bad input — an
// expression that does not parse, an unknown variable, a density that does not cover the
// integrand, impossible counts — is one line on stderr and exit code 2.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <tbb/info.h>

#include "cli/command.h"
#include "cli/expression.h"
#include "cli/integrate_adaptive.h"
#include "cli/integrate_support.h"
#include "cli/json.h"
#include "mc/estimators/control_variate.h"
#include "mc/estimators/crude.h"
#include "mc/estimators/importance.h"
#include "mc/estimators/latin_hypercube.h"
#include "mc/estimators/multiple_importance.h"
#include "mc/estimators/quasi_monte_carlo.h"
#include "mc/estimators/russian_roulette.h"
#include "mc/estimators/stratified.h"
#include "mc/mis.h"
#include "mc/statistics.h"

namespace ruleta::cli {
namespace {

struct Args {
  std::string expression;
  int dim = 1;
  std::string lower = "0", upper = "1";
  std::string method = "crude";
  std::string samples = "1000000";
  std::uint64_t seed = 1;
  std::vector<std::string> pdfs, inverse_cdfs;
  std::string tabulate;
  std::string heuristic = "power";
  std::optional<double> beta;
  std::string control;
  std::optional<double> control_integral, coefficient;
  double survival = 0.5;
  std::string replicates = "16";
  bool replicates_given = false;  // --replicates on the command line
  int threads = 0;
  bool json = false;
  std::optional<int> iterations, warmup;
  std::optional<double> alpha;
  std::optional<double> defensive;
  std::optional<double> growth;
  bool no_fallback = false;
};

struct Outcome {
  mc::Estimate estimate;
  std::string design;  // how the samples were laid out, for the human output
  JsonObject extra;    // method-specific JSON keys
  std::string warning;  // printed to stderr (e.g. VEGAS iterations that disagree)
};

// Importance sampling is biased where every density is 0 but f is not — and no sample drawn
// from those densities can ever see it. So look before sampling: on a grid of 2¹⁴ cells.
void check_coverage(Expression& f, const std::vector<ExpressionTechnique>& techniques, const mc::Box& box) {
  const int cells = 1 << 14;
  const double a = box.lower(0), h = box.width(0) / cells;
  for (int i = 0; i < cells; ++i) {
    const double x[] = {a + (i + 0.5) * h};
    double covered = 0.0;
    for (const auto& t : techniques) covered += t.pdf(x);
    if (covered > 0.0) continue;
    const double fx = f(x[0]);
    if (fx != 0.0)
      throw UsageError(std::string(techniques.size() > 1 ? "every --pdf is" : "--pdf is") + " 0 at x = " +
                       format_number(x[0]) + " where EXPR = " + format_number(fx) +
                       " (the density must be positive wherever the integrand is not zero)");
  }
}

Outcome run(const Args& a) {
  if (a.dim < 1 || a.dim > 1000) throw UsageError("--dim must lie in [1, 1000], got " + std::to_string(a.dim));
  const std::size_t d = static_cast<std::size_t>(a.dim);
  const mc::Box box = parse_box(a.lower, a.upper, d);
  const std::uint64_t n = parse_count(a.samples, "--samples");
  if (n < 2) throw UsageError("--samples must be at least 2");
  const int threads = resolve_threads(a.threads);
  mc::RunOptions opt;
  opt.seed = a.seed;
  opt.threads = threads;

  ThreadLocalExpression f_expr(Expression(a.expression, point_variables(d), "EXPR"), threads);
  const std::string& m = a.method;
  // Methods whose points are uniform: their sample values are f, whose tail k̂ tells whether the
  // variance (or the integral) exists (mc/pareto_tail.h).
  const bool uniform_points = m == "crude" || m == "stratified" || m == "lhs" || m == "halton" || m == "sobol";
  // And importance sampling, whose sample values are f/p: a density too light where f is not is
  // the classic heavy tail (PSIS's own use).
  const bool measure_tail = uniform_points || m == "importance";
  TailRecorder tail(n, threads);
  if (m == "importance") tail.divide_by_density();
  const ExpressionIntegrand f{&f_expr, measure_tail ? &tail : nullptr};
  const bool wants_densities = m == "importance" || m == "mis";
  if (!wants_densities && !a.pdfs.empty())
    throw UsageError("--pdf is used only by --method importance or mis (method is " + m + ")");
  if (m != "control" && !a.control.empty())
    throw UsageError("--control is used only by --method control (method is " + m + ")");

  if (!is_adaptive_method(m) && (a.iterations || a.warmup || a.alpha))
    throw UsageError("--iterations, --warmup and --alpha apply to --method vegas and miser only");
  if (!is_adaptive_method(m) && a.defensive) throw UsageError("--defensive applies to --method vegas only");  // miser: validate_adaptive_options
  if (!is_adaptive_method(m) && a.growth) throw UsageError("--growth applies to --method vegas only");
  if (!is_adaptive_method(m) && a.no_fallback) throw UsageError("--no-fallback applies to --method vegas only");
  Outcome out;
  if (is_adaptive_method(m)) {
    AdaptiveOptions o;
    o.method = m;
    o.samples = n;
    o.iterations = a.iterations;
    o.alpha = a.alpha;
    o.beta = a.beta;
    o.warmup = a.warmup;
    o.defensive = a.defensive;
    o.growth = a.growth;
    o.no_fallback = a.no_fallback;
    o.seed = a.seed;
    o.threads = a.threads;
    validate_adaptive_options(o, d);
    const mc::AdaptiveResult r = integrate_adaptive(f_expr.prototype(), box, o);
    out.estimate = r.estimate;
    out.extra.raw_fields(adaptive_json_fields(r));
    out.warning = adaptive_warning(r);
    if (m == "vegas") {
      if (!r.uniform_fallback)
        out.design = std::to_string(r.iterations) + " iterations (" + std::to_string(r.warmup_iterations) +
                     " warm-up), χ²/dof = " + format_number(r.chi2_dof) + ", Q = " + format_number(r.chi2_q);
      else
        out.design = "uniform fallback after iteration " + std::to_string(r.iterations - 1) +
                     ": adaptation did not beat plain Monte Carlo (docs/adaptive.md, \"Uniform fallback\"), so the "
                     "estimate is uniform stratified sampling on the last " +
                     std::to_string(r.per_iteration.back().evaluations) +
                     " evaluations; --method miser may suit this integrand better (docs/adaptive.md, \"Which method\")";
    }
  } else if (m == "crude") {
    out.estimate = mc::crude(f, box, n, opt);
  } else if (m == "stratified") {
    const auto design = stratified_design(n, d, a.replicates_given ? parse_replicates(a.replicates) : 0);
    out.estimate = mc::stratified(f, box, design, opt);
    out.design = std::to_string(design.strata_per_axis) + "^" + std::to_string(d) + " strata × " +
                 std::to_string(design.samples_per_stratum) + " samples" +
                 (design.replicates ? " × " + std::to_string(design.replicates) + " replicates" : "");
  } else if (m == "lhs" || m == "halton" || m == "sobol") {
    const std::uint32_t r = parse_replicates(a.replicates);
    if (n / r < 1) throw UsageError("--samples must be at least --replicates (" + std::to_string(r) + ")");
    const std::uint64_t per = n / r;
    if (m == "lhs")
      out.estimate = mc::latin_hypercube(f, box, per, r, opt);
    else
      out.estimate = mc::quasi_monte_carlo(f, box, m == "halton" ? mc::QmcSequence::halton : mc::QmcSequence::sobol,
                                           per, r, opt);
    out.design = std::to_string(r) + " replicates × " + std::to_string(per) + " points";
  } else if (wants_densities) {
    if (d != 1) throw UsageError("--method " + m + " takes 1-D densities on the command line (--dim is " + std::to_string(d) + ")");
    const TechniqueSet set(a.pdfs, a.inverse_cdfs, a.tabulate, box, threads);
    const auto& techniques = set.techniques();
    check_coverage(f_expr.prototype(), techniques, box);
    try {
      if (m == "importance") {
        if (techniques.size() != 1)
          throw UsageError("--method importance takes exactly one --pdf (got " + std::to_string(techniques.size()) + "); use --method mis to combine several");
        out.estimate = mc::importance(f, RecordingTechnique{&techniques[0], &tail}, n, opt);
      } else {
        if (techniques.size() < 2) throw UsageError("--method mis needs at least two --pdf techniques");
        const double parameter = a.beta.value_or(a.heuristic == "cutoff" ? 0.1 : 2.0);
        mc::mis::Heuristic h;
        try {
          h = mc::mis::parse_heuristic(a.heuristic, parameter);
        } catch (const std::invalid_argument& e) {
          throw UsageError(std::string("--heuristic: ") + e.what());
        }
        std::vector<std::uint64_t> counts(techniques.size(), n / techniques.size());
        for (std::size_t i = 0; i < n % techniques.size(); ++i) ++counts[i];
        out.estimate = mc::mis_multi_sample(f, std::span<const ExpressionTechnique>(techniques), counts, h, opt);
        out.design = std::to_string(techniques.size()) + " techniques, " + std::string(mc::mis::name(h.kind)) +
                     (h.kind == mc::mis::Kind::power ? " heuristic, β = " + format_number(h.parameter)
                      : h.kind == mc::mis::Kind::cutoff ? " heuristic, α = " + format_number(h.parameter)
                                                         : " heuristic");
        out.extra.add("heuristic", std::string(mc::mis::name(h.kind)));
      }
    } catch (const mc::ImportanceError& e) {
      throw UsageError(std::string("--pdf: ") + e.what());
    }
  } else if (m == "control") {
    if (a.control.empty()) throw UsageError("--method control needs --control EXPR and --control-integral J");
    if (!a.control_integral) throw UsageError("--control needs --control-integral J (the exact ∫ of the control)");
    ThreadLocalExpression g_expr(Expression(a.control, point_variables(d), "--control"), threads);
    const ExpressionIntegrand g{&g_expr};
    const auto r = a.coefficient ? mc::control_variate(f, g, *a.control_integral, box, n, opt, *a.coefficient)
                                 : mc::control_variate_regression(f, g, *a.control_integral, box, n, opt);
    out.estimate = r.estimate;
    out.design = std::string(a.coefficient ? "fixed" : "estimated") + " coefficient c = " + format_number(r.coefficient) +
                 ", correlation ρ = " + format_number(r.correlation);
    out.extra.add("coefficient", r.coefficient).add("correlation", r.correlation);
  } else if (m == "roulette") {
    if (!(a.survival > 0.0 && a.survival <= 1.0)) throw UsageError("--survival must lie in (0, 1]");
    out.estimate = mc::russian_roulette(f, box, a.survival, n, opt);
    out.design = "survival probability P = " + format_number(a.survival);
  } else {
    throw UsageError("unknown --method '" + m +
                     "' (expected crude, stratified, lhs, importance, mis, control, roulette, halton, sobol, vegas, miser)");
  }
  if (measure_tail) {
    const double k = tail.tail_shape();
    out.extra.add("tail_shape", k);
    if (k >= mc::heavy_tail_shape) {
      char buf[420];
      std::snprintf(buf, sizeof buf,
                    "warning: the largest values of %s have a heavy tail (Pareto shape k = %.2f >= %.2g; "
                    "k >= 0.5: no finite variance, k >= 1: the integral may not exist): the standard error is not "
                    "to be trusted; %s",
                    m == "importance" ? "f/p" : "the integrand", k, mc::heavy_tail_shape,
                    m == "importance" ? "the density is too light where the integrand is not (f/p grows without bound)"
                                      : "remove the singularity (a change of variables, --method importance)");
      if (!out.warning.empty()) out.warning += '\n';
      out.warning += buf;
    }
  }
  return out;
}

void print(const Args& a, const Outcome& out) {
  const mc::Estimate& e = out.estimate;
  if (!out.warning.empty()) std::cerr << out.warning << '\n';
  const double z = e.replicates > 1 ? mc::student_t_quantile(0.975, double(e.replicates - 1)) : 1.959963984540054;
  if (a.json) {
    JsonObject j;
    j.add("method", a.method).add("estimate", e.value).add("stderr", e.standard_error)
        .add("ci95", std::vector<double>{e.value - z * e.standard_error, e.value + z * e.standard_error})
        .add("samples", e.samples).add("evaluations", e.evaluations).add("seconds", e.seconds)
        .add("evaluations_per_second", e.seconds > 0 ? double(e.evaluations) / e.seconds : 0.0)
        .add("dim", a.dim).add("seed", a.seed);
    if (e.replicates) j.add("replicates", e.replicates);
    std::string extra = out.extra.str();
    std::string body = j.str();
    if (extra.size() > 2) body = body.substr(0, body.size() - 1) + ", " + extra.substr(1);
    std::cout << body << '\n';
    return;
  }
  std::cout << "method      " << a.method << (out.design.empty() ? "" : " (" + out.design + ")") << '\n'
            << "estimate    " << format_number(e.value) << " ± " << format_number(e.standard_error)
            << " (standard error)\n"
            << "95% CI      [" << format_number(e.value - z * e.standard_error) << ", "
            << format_number(e.value + z * e.standard_error) << "]"
            << (e.replicates > 1 ? " (Student t, " + std::to_string(e.replicates - 1) + " dof)" : "") << '\n'
            << "samples     " << e.samples << " (" << e.evaluations << " evaluations)\n"
            << "time        " << format_number(e.seconds) << " s, "
            << format_rate(e.seconds > 0 ? double(e.evaluations) / e.seconds : 0.0) << " evaluations/s\n";
}

}  // namespace

void register_integrate(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("integrate", "Monte Carlo estimate of an integral, with its standard error");
  cmd->add_option("EXPR", args->expression, "integrand: muparser expression in x (d = 1) or x1..xD")->required();
  cmd->add_option("--dim", args->dim, "dimension D")->capture_default_str();
  cmd->add_option("--lower", args->lower, "lower bound(s): one number, or D comma-separated")->capture_default_str();
  cmd->add_option("--upper", args->upper, "upper bound(s): one number, or D comma-separated")->capture_default_str();
  cmd->add_option("--method", args->method,
                  "crude, stratified, lhs, importance, mis, control, roulette, halton, sobol, vegas, miser")
      ->capture_default_str();
  cmd->add_option("--samples", args->samples, "number of samples N (integrand evaluations)")->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed: the same seed gives the same bits with any --threads")->capture_default_str();
  cmd->add_option("--pdf", args->pdfs, "importance density in x on [lower, upper] (repeat for MIS)");
  cmd->add_option("--inverse-cdf", args->inverse_cdfs, "inverse CDF of the matching --pdf, in u ∈ [0,1)");
  cmd->add_option("--tabulate", args->tabulate, "tabulate each --pdf on BINS cells instead of an inverse CDF");
  cmd->add_option("--heuristic", args->heuristic, "MIS weights: average, maximum, balance, power, cutoff")->capture_default_str();
  cmd->add_option("--beta", args->beta,
                  "mis: power heuristic exponent β (default 2), or α with --heuristic cutoff; vegas: stratification damping β");
  cmd->add_option("--iterations", args->iterations, "vegas: iterations (warm-up included; default: the warm-up + 3)");
  cmd->add_option("--warmup", args->warmup,
                  "vegas: warm-up iterations discarded from the result (default: 1, up to 3 when the lattice is coarse; docs/adaptive.md)");
  cmd->add_option("--alpha", args->alpha, "vegas: grid damping α; miser: variance exponent of the allocation");
  cmd->add_option("--growth", args->growth,
                  "vegas: each main iteration gets this many times the evaluations of the one before (default 1)");
  cmd->add_option("--defensive", args->defensive,
                  "vegas: fraction λ ∈ [0, 1) of the evaluations drawn uniformly; they alone cover where the grid "
                  "samples more sparsely (defensive sampling: honest error bars where the grid starves a region)");
  cmd->add_flag("--no-fallback", args->no_fallback,
                "vegas: keep adapting even when an iteration does not beat plain Monte Carlo at 95 % confidence "
                "(by default the rest of the run then samples uniformly; docs/adaptive.md, \"Uniform fallback\")");
  cmd->add_option("--control", args->control, "control variate g(x) with known integral");
  cmd->add_option("--control-integral", args->control_integral, "the exact integral J of --control over the box");
  cmd->add_option("--coefficient", args->coefficient, "fixed control coefficient c (default: estimated optimum)");
  cmd->add_option("--survival", args->survival, "Russian roulette survival probability P")->capture_default_str();
  cmd->add_option("--replicates", args->replicates, "independent replicates for lhs, halton, sobol (and stratified with 1 sample per stratum)")->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (0 = all cores)")->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([args, cmd, &exit_code] {
    args->replicates_given = cmd->count("--replicates") > 0;
    print(*args, run(*args));
    exit_code = exit_ok;
  });
}

}  // namespace ruleta::cli
