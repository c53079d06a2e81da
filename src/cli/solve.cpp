// ruleta solve: a Fredholm equation of the second kind on [0,1]^d by random walks.
//
//   ruleta solve --kernel EXPR(x,y) --source EXPR(x) [--dim D] --at X0[,X0b...]
//                [--functional EXPR(x)]
//                [--method series|roulette|subcritical|nee|adjoint|nystrom] [--length L]
//                [--survival P] [--walks N] [--seed S] [--json] [--nodes N] [--threads T]
//
// Solves f(x) = g(x) + ∫ K(x, y) f(y) dy (K = --kernel, g = --source) at the points of --at,
// or the functional ⟨w, f⟩ = ∫ w f for w = --functional (then without --at). Variables: x, y
// in 1-D; x1..xD and y1..yD (x, y alias x1, y1) otherwise. Points: numbers separated by
// commas; in 2-D and 3-D either grouped D at a time ("0.1,0.2,0.5,0.5" = two points) or with
// coordinates joined by colons ("0.1:0.2,0.5:0.5").
//
// Methods (docs/integral-equations.md):
//   series       Neumann series truncated after --length terms (default 10): biased
//   roulette     random walk with Russian roulette: survival --survival P, or from the weight
//   subcritical  survival P(x) = ∫K(x,y)dy and y ~ K(x,·)/P(x), tabulated (K ≥ 0, P < 1)
//   nee          next-event estimation: g sampled from a table of |g| at every vertex
//   adjoint      walks from the source scoring --functional (light tracing); needs --functional
//   nystrom      deterministic: Gauss–Legendre Nyström with --nodes per axis; its "stderr" is
//                |f_n − f_{n/2}|, an error estimate of the coarser solution
// Output: the estimate ± standard error per point, walks per second and mean walk length;
// --json: one object {method, estimate, stderr, walks, mean_length, seconds, ...}, with
// arrays for estimate and stderr when there are several points. Bad input: one line, exit 2.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <optional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/expression.h"
#include "cli/integrate_support.h"
#include "cli/number_parsing.h"
#include "mc/integral_equation/adjoint.h"
#include "mc/integral_equation/functional.h"
#include "mc/integral_equation/neumann_series.h"
#include "mc/integral_equation/next_event.h"
#include "mc/integral_equation/nystrom.h"
#include "mc/integral_equation/problem.h"
#include "mc/pareto_tail.h"
#include "mc/integral_equation/random_walk.h"
#include "mc/integral_equation/source_sampler.h"
#include "mc/integral_equation/subcritical.h"
#include "mc/parallel.h"

namespace ruleta::cli {

namespace ie = mc::integral_equation;

namespace {

struct SolveOptions {
  std::string kernel, source, functional, at, method = "roulette";
  std::string dim = "1", length, survival, walks = "100000", seed = "1", nodes, threads = "0";
  bool json = false;
};

double parse_double(const std::string& text, const std::string& what) {
  return parse_finite(text, "solve: " + what);
}

std::uint64_t parse_count(const std::string& text, const std::string& what, std::uint64_t lo,
                          std::uint64_t hi) {
  return parse_whole(text, "solve: " + what, lo, hi);
}

std::vector<ie::Point> parse_points(const std::string& text, std::size_t dim) {
  std::vector<double> numbers;
  std::vector<ie::Point> points;
  const bool colons = text.find(':') != std::string::npos;
  for (const std::string& item : split(text, ',')) {
    if (colons) {
      const auto coords = split(item, ':');
      if (coords.size() != dim)
        throw UsageError("solve: --at: point '" + trim(item) + "' has " +
                         std::to_string(coords.size()) + " coordinates, --dim is " +
                         std::to_string(dim));
      ie::Point p{};
      for (std::size_t k = 0; k < dim; ++k) p[k] = parse_double(trim(coords[k]), "--at");
      points.push_back(p);
    } else {
      numbers.push_back(parse_double(trim(item), "--at"));
    }
  }
  if (!colons) {
    if (numbers.size() % dim != 0)
      throw UsageError("solve: --at: " + std::to_string(numbers.size()) +
                       " numbers do not make points of dimension " + std::to_string(dim) +
                       " (give D numbers per point, or join coordinates with ':')");
    for (std::size_t i = 0; i < numbers.size(); i += dim) {
      ie::Point p{};
      for (std::size_t k = 0; k < dim; ++k) p[k] = numbers[i + k];
      points.push_back(p);
    }
  }
  if (points.empty()) throw UsageError("solve: --at: no points given");
  for (const ie::Point& p : points)
    for (std::size_t k = 0; k < dim; ++k)
      if (!(p[k] >= 0.0 && p[k] <= 1.0))
        throw UsageError("solve: --at: coordinate " + std::to_string(p[k]) +
                         " is outside the domain [0, 1]");
  return points;
}

// K(x, y) from an expression with slots x1..xD, y1..yD (one parser per thread).
struct ExpressionKernel {
  ThreadLocalExpression* expr;
  std::size_t dim;
  double operator()(std::span<const double> x, std::span<const double> y) const {
    double v[2 * ie::max_dim];
    for (std::size_t k = 0; k < dim; ++k) v[k] = x[k], v[dim + k] = y[k];
    return expr->local()(std::span<const double>(v, 2 * dim));
  }
};

// g(x) or w(x) from an expression with slots x1..xD.
struct ExpressionFunction {
  ThreadLocalExpression* expr;
  double operator()(std::span<const double> x) const { return expr->local()(x); }
};

// With a fixed survival probability the weights of a divergent series grow without the walks
// growing long, so neither the length cap nor weight overflow can catch it: refuse kernels
// whose row norm ‖T‖∞ = sup_x ∫|K(x,y)| dy (midpoint estimate on a grid) is not below 1,
// the standard sufficient condition for the Neumann series to converge.
void check_row_norm_for_fixed_survival(const ExpressionKernel& k, std::size_t dim) {
  const std::size_t n = dim == 1 ? 64 : dim == 2 ? 16 : 8, cells = dim == 1 ? n : dim == 2 ? n * n : n * n * n;
  const ie::CellGrid grid(dim, n);
  ie::Point x{}, y{};
  double worst = 0.0, at = 0.0;
  for (std::size_t i = 0; i < cells; ++i) {
    grid.center(i, ie::coords(x, dim));
    double row = 0.0;
    for (std::size_t j = 0; j < cells; ++j) {
      grid.center(j, ie::coords(y, dim));
      row += std::abs(k(ie::coords(x, dim), ie::coords(y, dim)));
    }
    row /= double(cells);
    if (row > worst) worst = row, at = x[0];
  }
  if (!(worst < 1.0))
    throw UsageError("solve: with a fixed --survival a divergent walk cannot be detected, and sup_x ∫|K(x,y)| dy ≈ " +
                     std::to_string(worst) + " ≥ 1 (at x1 = " + std::to_string(at) +
                     "): the Neumann series may diverge; omit --survival (weight roulette), or use --method "
                     "subcritical or nystrom");
}

// Hostile input: the expressions must be finite on a grid of interior points.
void check_finite(const ExpressionKernel& k, const ExpressionFunction& g, std::size_t dim) {
  const std::size_t n = dim == 1 ? 9 : dim == 2 ? 5 : 3, cells = dim == 1 ? n : dim == 2 ? n * n : n * n * n;
  const ie::CellGrid grid(dim, n);
  ie::Point x{}, y{};
  for (std::size_t i = 0; i < cells; ++i) {
    grid.center(i, ie::coords(x, dim));
    const double gx = g(ie::coords(x, dim));
    if (!std::isfinite(gx))
      throw UsageError("solve: --source is not finite (" + std::to_string(gx) + ") at x1 = " +
                       std::to_string(x[0]));
    for (std::size_t j = 0; j < cells; ++j) {
      grid.center(j, ie::coords(y, dim));
      const double kxy = k(ie::coords(x, dim), ie::coords(y, dim));
      if (!std::isfinite(kxy))
        throw UsageError("solve: --kernel is not finite (" + std::to_string(kxy) + ") at x1 = " +
                         std::to_string(x[0]) + ", y1 = " + std::to_string(y[0]));
    }
  }
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

struct Result {
  std::vector<double> value, error;
  std::vector<double> tail_shape;  // per point (walk methods)
  std::uint64_t walks = 0;        // per point (or for the functional)
  double mean_length = 0.0;       // over all walks
  double seconds = 0.0;
  std::string detail;             // e.g. "survival from the weight"
};

int run_solve(const SolveOptions& o) {
  static const std::vector<std::string> methods = {"series", "roulette", "subcritical",
                                                   "nee",    "adjoint",  "nystrom"};
  bool known = false;
  for (const auto& m : methods) known = known || m == o.method;
  if (!known)
    throw UsageError("solve: --method: unknown method '" + o.method +
                     "' (series, roulette, subcritical, nee, adjoint or nystrom)");
  if (o.kernel.empty()) throw UsageError("solve: --kernel EXPR(x,y) is required");
  if (o.source.empty()) throw UsageError("solve: --source EXPR(x) is required");
  const std::size_t dim = parse_count(o.dim, "--dim", 1, ie::max_dim);
  const bool want_functional = !o.functional.empty();
  if (want_functional && !o.at.empty())
    throw UsageError("solve: give either --at (points) or --functional, not both");
  if (!want_functional && o.at.empty())
    throw UsageError(o.method == "adjoint"
                         ? "solve: --method adjoint estimates a functional: give --functional EXPR(x)"
                         : "solve: --at X0[,X0b...] (or --functional EXPR(x)) is required");
  if (o.method == "adjoint" && !want_functional)
    throw UsageError("solve: --method adjoint estimates a functional: give --functional EXPR(x)");
  const std::vector<ie::Point> points = want_functional ? std::vector<ie::Point>{} : parse_points(o.at, dim);
  const std::uint64_t walks = parse_count(o.walks, "--walks", 2, std::uint64_t{1} << 40);
  const std::uint64_t seed = parse_count(o.seed, "--seed", 0, UINT64_MAX);
  const int threads = resolve_threads(static_cast<int>(parse_count(o.threads, "--threads", 0, 1024)));
  if (!o.length.empty() && o.method != "series")
    throw UsageError("solve: --length applies to --method series only");
  if (!o.nodes.empty() && o.method != "nystrom")
    throw UsageError("solve: --nodes applies to --method nystrom only");
  const bool walk_roulette = o.method == "roulette" || o.method == "nee" || o.method == "adjoint";
  if (!o.survival.empty() && !walk_roulette)
    throw UsageError("solve: --survival applies to --method roulette, nee and adjoint only");
  ie::Roulette roulette = ie::Roulette::from_weight();
  if (!o.survival.empty()) {
    const double p = parse_double(o.survival, "--survival");
    if (!(p > 0.0 && p < 1.0))
      throw UsageError("solve: --survival must be in (0, 1), got " + o.survival);
    roulette = ie::Roulette::fixed(p);
  }
  const std::uint64_t length =
      o.length.empty() ? 10 : parse_count(o.length, "--length", 0, ie::max_series_length);

  auto x_slots = point_variables(dim, "x");
  auto kernel_slots = x_slots;
  for (auto& s : point_variables(dim, "y")) kernel_slots.push_back(s);
  ThreadLocalExpression kernel_expr(Expression(o.kernel, kernel_slots, "--kernel"), threads);
  ThreadLocalExpression source_expr(Expression(o.source, x_slots, "--source"), threads);
  std::optional<ThreadLocalExpression> weight_expr;
  if (want_functional) weight_expr.emplace(Expression(o.functional, x_slots, "--functional"), threads);
  const ExpressionKernel kernel{&kernel_expr, dim};
  const ExpressionFunction source{&source_expr};
  const ExpressionFunction weight{want_functional ? &*weight_expr : nullptr};
  check_finite(kernel, source, dim);
  if (!o.survival.empty()) check_row_norm_for_fixed_survival(kernel, dim);

  const ie::FredholmProblem problem{kernel, source, dim};
  const mc::RunOptions run{seed, threads, 1u << 12};
  const ie::WalkOptions walk{roulette};
  Result result;
  result.walks = walks;
  mc::Stopwatch clock;
  std::uint64_t total_steps = 0, total_walks = 0;
  const auto record = [&](const ie::WalkEstimate& e) {
    result.value.push_back(e.estimate.value);
    result.error.push_back(e.estimate.standard_error);
    result.tail_shape.push_back(e.tail_shape);
    total_steps += e.estimate.evaluations;
    total_walks += e.estimate.samples;
  };
  // Runs a pointwise primary estimator score(problem', x0, rng) at every point or as a functional.
  const auto pointwise = [&](const auto& score) {
    if (want_functional) {
      record(ie::functional(dim, weight, walks, run, score));
    } else {
      for (std::size_t k = 0; k < points.size(); ++k)
        record(ie::run_walks(walks, k, run, [&](mc::RandomStream& rng) { return score(points[k], rng); }));
    }
  };
  const std::string survival_text =
      roulette.kind == ie::Roulette::Kind::fixed ? "survival " + o.survival : "survival from the weight";

  try {
    if (o.method == "series") {
      result.detail = std::to_string(length) + " terms after g (biased by the rest)";
      pointwise([&](const ie::Point& x0, mc::RandomStream& rng) {
        return ie::neumann_series_score(problem, x0, length, rng);
      });
    } else if (o.method == "roulette") {
      result.detail = survival_text;
      pointwise([&](const ie::Point& x0, mc::RandomStream& rng) {
        return ie::random_walk_score(problem, x0, rng, walk);
      });
    } else if (o.method == "subcritical") {
      const auto sub = ie::with_subcritical_transition(problem);
      std::ostringstream d;
      d << "survival P(x) = integral of K(x,y) dy, tabulated; max P = " << sub.transition.max_survival();
      result.detail = d.str();
      const ie::WalkOptions w{ie::Roulette::subcritical()};
      pointwise([&](const ie::Point& x0, mc::RandomStream& rng) {
        return ie::random_walk_score(sub, x0, rng, w);
      });
    } else if (o.method == "nee") {
      result.detail = survival_text + "; g sampled from a table of |g|";
      const ie::TabulatedSource h(source, dim);
      const ie::NextEventOptions nee{walk};
      pointwise([&](const ie::Point& x0, mc::RandomStream& rng) {
        return ie::next_event_score(problem, h, x0, rng, nee);
      });
    } else if (o.method == "adjoint") {
      result.detail = survival_text + "; walks start from a table of |g|";
      const ie::TabulatedSource h(source, dim);
      record(ie::adjoint(problem, weight, h, walks, walk, run));
    } else {  // nystrom
      const std::size_t default_nodes = dim == 1 ? 128 : dim == 2 ? 32 : 10;
      const std::size_t max_axis = dim == 1 ? ie::max_nystrom_nodes : dim == 2 ? 64 : 16;
      const std::size_t n =
          o.nodes.empty() ? default_nodes : parse_count(o.nodes, "--nodes", 2, max_axis);
      result.detail = std::to_string(n) + " Gauss-Legendre nodes per axis; error estimate |f_n - f_n/2|";
      result.walks = 0;
      const auto fine = ie::nystrom(problem, n);
      const auto coarse = ie::nystrom(problem, (n + 1) / 2);
      if (want_functional) {
        const double v = fine.functional(weight);
        result.value.push_back(v);
        result.error.push_back(std::abs(v - coarse.functional(weight)));
      } else {
        for (const ie::Point& p : points) {
          const double v = fine(ie::coords(p, dim));
          result.value.push_back(v);
          result.error.push_back(std::abs(v - coarse(ie::coords(p, dim))));
        }
      }
    }
  } catch (const ie::DivergenceError& e) {
    throw UsageError(std::string("solve: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("solve: ") + e.what());
  } catch (const std::runtime_error& e) {
    if (o.method == "nystrom") throw UsageError(std::string("solve: ") + e.what());
    throw;
  }
  result.seconds = clock.seconds();
  result.mean_length = total_walks ? static_cast<double>(total_steps) / static_cast<double>(total_walks) : 0.0;
  const double walks_per_second = result.seconds > 0 ? static_cast<double>(total_walks) / result.seconds : 0.0;
  // The walks' scores too heavy-tailed for their error bar (mc/pareto_tail.h): one line.
  double worst = -std::numeric_limits<double>::infinity();
  for (double k : result.tail_shape)
    if (k > worst) worst = k;
  if (worst >= mc::heavy_tail_shape) {
    std::size_t heavy = 0;
    for (double k : result.tail_shape) heavy += k >= mc::heavy_tail_shape;
    std::fprintf(stderr,
                 "warning: the walks' scores have a heavy tail at %zu of %zu points (Pareto shape k up to %.2f >= "
                 "%.2g; k >= 0.5: no finite variance): the standard error is not to be trusted; look for a "
                 "singularity in the source or kernel\n",
                 heavy, result.tail_shape.size(), worst, mc::heavy_tail_shape);
  }

  if (o.json) {
    std::ostringstream j;
    const bool many = result.value.size() > 1;
    const auto list = [&](const std::vector<double>& v) {
      if (!many) return json_number(v[0]);
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json_number(v[i]);
      return s + "]";
    };
    j << "{\"method\": " << json_string(o.method) << ", \"dim\": " << dim;
    if (want_functional) {
      j << ", \"functional\": " << json_string(o.functional);
    } else {
      j << ", \"at\": [";
      for (std::size_t i = 0; i < points.size(); ++i) {
        j << (i ? ", " : "") << '[';
        for (std::size_t k = 0; k < dim; ++k) j << (k ? ", " : "") << json_number(points[i][k]);
        j << ']';
      }
      j << ']';
    }
    j << ", \"estimate\": " << list(result.value) << ", \"stderr\": " << list(result.error)
      << ", \"walks\": " << result.walks << ", \"mean_length\": " << json_number(result.mean_length)
      << ", \"seconds\": " << json_number(result.seconds)
      << ", \"walks_per_second\": " << json_number(walks_per_second) << ", \"seed\": " << seed
      << (result.tail_shape.empty() ? std::string() : ", \"tail_shape\": " + list(result.tail_shape))
      << ", \"detail\": " << json_string(result.detail) << "}\n";
    std::cout << j.str();
  } else {
    std::cout << "ruleta solve: " << o.method << " (" << result.detail << "), dim " << dim << "\n";
    char buf[256];
    for (std::size_t i = 0; i < result.value.size(); ++i) {
      std::string where;
      if (want_functional) {
        where = "<w, f>";
      } else {
        where = "f(";
        for (std::size_t k = 0; k < dim; ++k) {
          std::snprintf(buf, sizeof buf, "%s%g", k ? ", " : "", points[i][k]);
          where += buf;
        }
        where += ")";
      }
      std::snprintf(buf, sizeof buf, "  %s = %.10g +- %.3g\n", where.c_str(), result.value[i], result.error[i]);
      std::cout << buf;
    }
    if (o.method == "nystrom") {
      std::snprintf(buf, sizeof buf, "  %.3g s\n", result.seconds);
    } else {
      std::snprintf(buf, sizeof buf, "  %llu walks%s, %.4g walks/s, mean walk length %.4g, %.3g s\n",
                    static_cast<unsigned long long>(walks), want_functional ? "" : " per point",
                    walks_per_second, result.mean_length, result.seconds);
    }
    std::cout << buf;
  }
  return exit_ok;
}

}  // namespace

void register_solve(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "solve", "Fredholm equation f(x) = g(x) + integral of K(x,y) f(y) dy on [0,1]^d by random walks");
  auto o = std::make_shared<SolveOptions>();
  cmd->add_option("--kernel", o->kernel, "K(x,y): muparser expression of x, y (or x1..xD, y1..yD)");
  cmd->add_option("--source", o->source, "g(x): muparser expression of x (or x1..xD)");
  cmd->add_option("--dim", o->dim, "dimension D of the domain [0,1]^D: 1, 2 or 3 (default 1)");
  cmd->add_option("--at", o->at,
                  "points x0: comma-separated; in 2-D/3-D D numbers per point or coordinates "
                  "joined by ':'");
  cmd->add_option("--functional", o->functional, "w(x): estimate <w, f> = integral of w f instead");
  cmd->add_option("--method", o->method,
                  "series|roulette|subcritical|nee|adjoint|nystrom (default roulette)");
  cmd->add_option("--length", o->length, "terms of the truncated series (method series; default 10)");
  cmd->add_option("--survival", o->survival,
                  "fixed survival probability P in (0,1) (default: survival from the weight)");
  cmd->add_option("--walks", o->walks, "walks per point (default 100000)");
  cmd->add_option("--seed", o->seed, "seed (default 1)");
  cmd->add_option("--nodes", o->nodes, "Gauss-Legendre nodes per axis (method nystrom)");
  cmd->add_option("--threads", o->threads, "threads (default 0: all); results do not depend on it");
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o, &exit_code] { exit_code = run_solve(*o); });
}

}  // namespace ruleta::cli
