// ruleta solve: a Fredholm equation of the second kind on [0,1]^d by random walks.
//
//   ruleta solve --kernel EXPR(x,y) --source EXPR(x) [--dim D] --at X0[,X0b...]
//                [--functional EXPR(x)] [--method M] [--length L] [--survival P]
//                [--walks N] [--seed S] [--json] [--nodes N] [--threads T]
//
// Solves f(x) = g(x) + ∫ K(x, y) f(y) dy (K = --kernel, g = --source) at the points of --at,
// or the functional ⟨w, f⟩ = ∫ w f for w = --functional (then without --at). Variables: x, y
// in 1-D; x1..xD and y1..yD (x, y alias x1, y1) otherwise. Points: numbers separated by
// commas; in 2-D and 3-D either grouped D at a time ("0.1,0.2,0.5,0.5" = two points) or with
// coordinates joined by colons ("0.1:0.2,0.5:0.5"). The methods and the options each reads
// are the table of cli/solve_methods.h (docs/integral-equations.md).
//
// Output: the block of cli/result_text.h, the estimate and its 95 % interval per point;
// --json: one object {method, estimate, stderr, ci95, walks, mean_length, seconds, ...}, with
// arrays for estimate, stderr, ci95 and tail_shape when there are several points. Bad input:
// one line, exit 2.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/expression.h"
#include "cli/heavy_tail_warning.h"
#include "cli/integrate_support.h"
#include "cli/json.h"
#include "cli/number_parsing.h"
#include "cli/result_text.h"
#include "cli/solve_methods.h"
#include "mc/integral_equation/roulette.h"

namespace ruleta::cli {

namespace ie = mc::integral_equation;

namespace {

struct Solved {
  SolveOutcome outcome;
  std::string method;
  std::size_t dim = 1;
  std::vector<ie::Point> points;
  std::uint64_t seed = 0;
  double seconds = 0.0;
  double mean_length() const {
    return outcome.total_walks ? double(outcome.steps) / double(outcome.total_walks) : 0.0;
  }
  double walks_per_second() const {
    return seconds > 0 ? double(outcome.total_walks) / seconds : 0.0;
  }
};

Solved solve(const SolveArgs& o) {
  const auto& row = solve_methods().choose(o.method, o.given);
  if (o.kernel.empty()) throw UsageError("--kernel EXPR(x,y) is required");
  if (o.source.empty()) throw UsageError("--source EXPR(x) is required");
  const std::size_t dim = parse_whole(o.dim, "--dim", 1, ie::max_dim);
  const bool want_functional = !o.functional.empty();
  if (want_functional && !o.at.empty())
    throw UsageError("give either --at (points) or --functional, not both");
  if (o.method == "adjoint" && !want_functional)
    throw UsageError("--method adjoint estimates a functional: give --functional EXPR(x)");
  if (!want_functional && o.at.empty())
    throw UsageError("--at X0[,X0b...] (or --functional EXPR(x)) is required");
  Solved s;
  s.method = row.info.name;
  s.dim = dim;
  s.points = want_functional ? std::vector<ie::Point>{} : parse_points(o.at, dim);
  const std::uint64_t walks = parse_whole(o.walks, "--walks", 2, std::uint64_t{1} << 40);
  s.seed = parse_seed(o.seed);
  const int threads =
      resolve_threads(static_cast<int>(parse_whole(o.threads, "--threads", 0, 1024)));
  ie::Roulette roulette = ie::Roulette::from_weight();
  if (!o.survival.empty()) {
    const double p = parse_finite(o.survival, "--survival");
    if (!(p > 0.0 && p < 1.0)) throw UsageError("--survival must be in (0, 1), got " + o.survival);
    roulette = ie::Roulette::fixed(p);
  }

  auto x_slots = point_variables(dim, "x");
  auto kernel_slots = x_slots;
  for (auto& slot : point_variables(dim, "y")) kernel_slots.push_back(slot);
  ThreadLocalExpression kernel_expr(Expression(o.kernel, kernel_slots, "--kernel"), threads);
  ThreadLocalExpression source_expr(Expression(o.source, x_slots, "--source"), threads);
  std::optional<ThreadLocalExpression> weight_expr;
  if (want_functional)
    weight_expr.emplace(Expression(o.functional, x_slots, "--functional"), threads);
  const ExpressionKernel kernel{&kernel_expr, dim};
  const ExpressionFunction source{&source_expr};
  check_finite(kernel, source, dim);
  if (!o.survival.empty()) check_row_norm_for_fixed_survival(kernel, dim);

  const ExpressionProblem problem{kernel, source, dim};
  const SolveRun run{o,
                     dim,
                     s.points,
                     problem,
                     ExpressionFunction{want_functional ? &*weight_expr : nullptr},
                     walks,
                     mc::RunOptions{s.seed, threads, 1u << 12},
                     roulette};
  const mc::Stopwatch clock;
  try {
    s.outcome = row.run(run);
  } catch (const ie::DivergenceError& e) {
    throw UsageError(e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  s.seconds = clock.seconds();
  return s;
}

void print_json(const Solved& s, const SolveArgs& o) {
  const SolveOutcome& out = s.outcome;
  const bool many = out.value.size() > 1;
  const double z = confidence_z(0);
  std::vector<std::vector<double>> ci;
  for (std::size_t i = 0; i < out.value.size(); ++i)
    ci.push_back({out.value[i] - z * out.error[i], out.value[i] + z * out.error[i]});
  // One number per estimate, or an array of them with several points.
  const auto per_point = [&](JsonObject& j, const std::string& key, const std::vector<double>& v) {
    if (many)
      j.add(key, v);
    else
      j.add(key, v[0]);
  };
  JsonObject j;
  j.add("method", s.method).add("dim", static_cast<std::uint64_t>(s.dim));
  if (s.points.empty()) {
    j.add("functional", o.functional);
  } else {
    std::vector<std::vector<double>> at;
    for (const ie::Point& p : s.points)
      at.emplace_back(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(s.dim));
    j.add("at", at);
  }
  per_point(j, "estimate", out.value);
  per_point(j, "stderr", out.error);
  if (!out.deterministic) {
    if (many)
      j.add("ci95", ci);
    else
      j.add("ci95", ci[0]);
  }
  j.add("walks", out.walks)
      .add("mean_length", s.mean_length())
      .add("seconds", s.seconds)
      .add("walks_per_second", s.walks_per_second());
  if (!out.deterministic) j.add("seed", s.seed);
  if (!out.tail_shape.empty()) per_point(j, "tail_shape", out.tail_shape);
  j.add("detail", out.detail);
  std::cout << j.str() << '\n';
}

void print_text(const Solved& s) {
  const SolveOutcome& out = s.outcome;
  std::string text =
      text_row("method", s.method + " (" + out.detail + "), dim " + std::to_string(s.dim));
  for (std::size_t i = 0; i < out.value.size(); ++i) {
    const std::string where = s.points.empty() ? "<w, f>" : describe_point(s.points[i], s.dim);
    text += out.deterministic
                ? estimate_rows(where + " = ", out.value[i], out.error[i], 0.0,
                                "error estimate |f_n - f_n/2|")
                : estimate_rows(where + " = ", out.value[i], out.error[i], confidence_z(0));
  }
  if (out.deterministic) {
    text += text_row("samples", "none: deterministic quadrature") +
            text_row("time", format_number(s.seconds) + " s");
  } else {
    char length[32];
    std::snprintf(length, sizeof length, "%.4g", s.mean_length());
    text += text_row("samples", std::to_string(out.walks) + " walks" +
                                    (s.points.empty() ? "" : " per point") + " (mean walk length " +
                                    length + ")") +
            text_row("time", format_number(s.seconds) + " s, " + format_rate(s.walks_per_second()) +
                                 " walks/s");
  }
  std::cout << text;
}

}  // namespace

void register_solve(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "solve",
      "Fredholm equation f(x) = g(x) + integral of K(x,y) f(y) dy on [0,1]^d by random walks");
  auto o = std::make_shared<SolveArgs>();
  const auto& methods = solve_methods();
  cmd->add_option("--kernel", o->kernel, "K(x,y): muparser expression of x, y (or x1..xD, y1..yD)");
  cmd->add_option("--source", o->source, "g(x): muparser expression of x (or x1..xD)");
  cmd->add_option("--dim", o->dim, "dimension D of the domain [0,1]^D: 1, 2 or 3 (default 1)");
  cmd->add_option("--at", o->at,
                  "points x0: comma-separated; in 2-D/3-D D numbers per point or coordinates "
                  "joined by ':'");
  cmd->add_option("--functional", o->functional, "w(x): estimate <w, f> = integral of w f instead");
  cmd->add_option("--method", o->method, methods.names() + " (below; default roulette)");
  cmd->add_option("--length", o->length,
                  "terms of the truncated series (method series; default 10)");
  cmd->add_option("--survival", o->survival,
                  "fixed survival probability P in (0,1) (default: survival from the weight)");
  cmd->add_option("--walks", o->walks,
                  "walks per point (default 100000; 1e5 is a whole number too)");
  cmd->add_option("--seed", o->seed, "seed ≥ 0 (default 1)");
  cmd->add_option("--nodes", o->nodes, "Gauss-Legendre nodes per axis (method nystrom)");
  cmd->add_option("--threads,--nthreads", o->threads,
                  "threads (default 0: all); results do not depend on it");
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->footer(methods.help("roulette"));
  cmd->callback([o, cmd, &exit_code] {
    o->given = [cmd](const std::string& option) { return cmd->count(option) > 0; };
    const Solved s = solve(*o);
    const SolveOutcome& out = s.outcome;
    const std::string warning = heavy_tail_warning(
        out.tail_shape, "the walks' scores", "look for a singularity in the source or kernel");
    if (!warning.empty()) std::cerr << warning << '\n';
    if (o->json)
      print_json(s, *o);
    else
      print_text(s);
    exit_code = exit_ok;
  });
}

}  // namespace ruleta::cli
