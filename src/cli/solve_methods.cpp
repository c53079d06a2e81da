#include "cli/solve_methods.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cli/command.h"
#include "cli/number_parsing.h"
#include "mc/integral_equation/adjoint.h"
#include "mc/integral_equation/functional.h"
#include "mc/integral_equation/neumann_series.h"
#include "mc/integral_equation/next_event.h"
#include "mc/integral_equation/nystrom.h"
#include "mc/integral_equation/random_walk.h"
#include "mc/integral_equation/source_sampler.h"
#include "mc/integral_equation/subcritical.h"

namespace ruleta::cli {

namespace ie = mc::integral_equation;

namespace {

void record(SolveOutcome& out, const ie::WalkEstimate& e) {
  out.value.push_back(e.estimate.value);
  out.error.push_back(e.estimate.standard_error);
  out.tail_shape.push_back(e.tail_shape);
  out.steps += e.estimate.evaluations;
  out.total_walks += e.estimate.samples;
}

// Runs a pointwise primary estimator score(x0, rng) at every point, or as the functional.
template <class Score>
SolveOutcome pointwise(const SolveRun& r, std::string detail, const Score& score) {
  SolveOutcome out;
  out.walks = r.walks;
  out.detail = std::move(detail);
  if (r.points.empty()) {
    record(out, ie::functional(r.dim, r.weight, r.walks, r.run, score));
  } else {
    for (std::size_t k = 0; k < r.points.size(); ++k)
      record(out, ie::run_walks(r.walks, k, r.run,
                                [&](mc::RandomStream& rng) { return score(r.points[k], rng); }));
  }
  return out;
}

std::string survival_text(const SolveRun& r) {
  return r.roulette.kind == ie::Roulette::Kind::fixed ? "survival " + r.args.survival
                                                      : "survival from the weight";
}

SolveOutcome series(const SolveRun& r) {
  const std::uint64_t length =
      r.args.length.empty() ? 10 : parse_whole(r.args.length, "--length", 0, ie::max_series_length);
  return pointwise(r, std::to_string(length) + " terms after g (biased by the rest)",
                   [&](const ie::Point& x0, mc::RandomStream& rng) {
                     return ie::neumann_series_score(r.problem, x0, length, rng);
                   });
}

SolveOutcome roulette(const SolveRun& r) {
  const ie::WalkOptions walk{r.roulette};
  return pointwise(r, survival_text(r), [&](const ie::Point& x0, mc::RandomStream& rng) {
    return ie::random_walk_score(r.problem, x0, rng, walk);
  });
}

SolveOutcome subcritical(const SolveRun& r) {
  const auto sub = ie::with_subcritical_transition(r.problem);
  std::ostringstream d;
  d << "survival P(x) = integral of K(x,y) dy, tabulated; max P = "
    << sub.transition.max_survival();
  const ie::WalkOptions walk{ie::Roulette::subcritical()};
  return pointwise(r, d.str(), [&](const ie::Point& x0, mc::RandomStream& rng) {
    return ie::random_walk_score(sub, x0, rng, walk);
  });
}

SolveOutcome nee(const SolveRun& r) {
  const ie::TabulatedSource h(r.problem.source, r.dim);
  const ie::NextEventOptions options{ie::WalkOptions{r.roulette}};
  return pointwise(r, survival_text(r) + "; g sampled from a table of |g|",
                   [&](const ie::Point& x0, mc::RandomStream& rng) {
                     return ie::next_event_score(r.problem, h, x0, rng, options);
                   });
}

SolveOutcome adjoint(const SolveRun& r) {
  const ie::TabulatedSource h(r.problem.source, r.dim);
  SolveOutcome out;
  out.walks = r.walks;
  out.detail = survival_text(r) + "; walks start from a table of |g|";
  record(out, ie::adjoint(r.problem, r.weight, h, r.walks, ie::WalkOptions{r.roulette}, r.run));
  return out;
}

SolveOutcome nystrom(const SolveRun& r) {
  const std::size_t dim = r.dim;
  const std::size_t default_nodes = dim == 1 ? 128 : dim == 2 ? 32 : 10;
  const std::size_t max_axis = dim == 1 ? ie::max_nystrom_nodes : dim == 2 ? 64 : 16;
  const std::size_t n =
      r.args.nodes.empty() ? default_nodes : parse_whole(r.args.nodes, "--nodes", 2, max_axis);
  SolveOutcome out;
  out.deterministic = true;
  out.detail = std::to_string(n) + " Gauss-Legendre nodes per axis; error estimate |f_n - f_n/2|";
  try {
    const auto fine = ie::nystrom(r.problem, n);
    const auto coarse = ie::nystrom(r.problem, (n + 1) / 2);
    if (r.points.empty()) {
      const double v = fine.functional(r.weight);
      out.value.push_back(v);
      out.error.push_back(std::abs(v - coarse.functional(r.weight)));
    } else {
      for (const ie::Point& p : r.points) {
        const double v = fine(ie::coords(p, dim));
        out.value.push_back(v);
        out.error.push_back(std::abs(v - coarse(ie::coords(p, dim))));
      }
    }
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());  // a singular system: 1 is an eigenvalue of T
  }
  return out;
}

}  // namespace

const MethodTable<SolveMethod>& solve_methods() {
  const std::vector<std::string> walk = {"--walks", "--seed", "--threads"};
  const auto with_walk = [&](std::vector<std::string> own) {
    own.insert(own.end(), walk.begin(), walk.end());
    return own;
  };
  static const MethodTable<SolveMethod> table = {
      {{"series", "Neumann series truncated after --length terms (default 10): biased",
        with_walk({"--length"})},
       series},
      {{"roulette", "random walk, Russian roulette with survival --survival P or from the weight",
        with_walk({"--survival"})},
       roulette},
      {{"subcritical", "survival P(x) = ∫K(x,y)dy, y ~ K(x,·)/P(x), tabulated (K ≥ 0, P < 1)",
        with_walk({})},
       subcritical},
      {{"nee", "next-event estimation: g sampled from a table of |g| at every vertex",
        with_walk({"--survival"})},
       nee},
      {{"adjoint", "walks from the source scoring --functional (light tracing); needs --functional",
        with_walk({"--survival"})},
       adjoint},
      {{"nystrom",
        "deterministic Gauss–Legendre Nyström, --nodes per axis; error |f_n − f_n/2|",
        {"--nodes"}},
       nystrom},
  };
  return table;
}

}  // namespace ruleta::cli
