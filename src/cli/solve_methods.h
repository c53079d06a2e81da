// The methods of `ruleta solve` as one table (cli/method_table.h): series, roulette,
// subcritical, nee, adjoint, nystrom — each with its summary, the options it reads and the
// function that runs it (docs/integral-equations.md). solve.cpp parses the command line into
// SolveArgs, chooses the row and hands it a SolveRun.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cli/method_table.h"
#include "cli/solve_problem.h"
#include "mc/integral_equation/roulette.h"
#include "mc/parallel.h"

namespace ruleta::cli {

// The command line as typed; numbers are parsed by cli/number_parsing.h.
struct SolveArgs {
  std::string kernel, source, functional, at, method = "roulette";
  std::string dim = "1", length, survival, walks = "100000", seed = "1", nodes, threads = "0";
  bool json = false;
  OptionGiven given;  // whether an option was on the command line
};

// What every method gets.
struct SolveRun {
  const SolveArgs& args;
  std::size_t dim;
  std::vector<mc::integral_equation::Point> points;  // empty: estimate the functional ⟨w, f⟩
  const ExpressionProblem& problem;
  ExpressionFunction weight;  // w of --functional
  std::uint64_t walks;        // per point
  mc::RunOptions run;
  mc::integral_equation::Roulette roulette;  // --survival, or from the weight
};

struct SolveOutcome {
  std::vector<double> value, error;  // per point, or one for the functional
  std::vector<double> tail_shape;    // per point (walk methods)
  std::uint64_t walks = 0;           // per point; 0 for the deterministic nystrom
  std::uint64_t steps = 0, total_walks = 0;
  std::string detail;          // for the `method` row, e.g. "survival from the weight"
  bool deterministic = false;  // nystrom: `error` is |f_n − f_⌈n/2⌉|, not a standard error
};

using SolveMethod = SolveOutcome (*)(const SolveRun&);

const MethodTable<SolveMethod>& solve_methods();

}  // namespace ruleta::cli
