// What `ruleta solve` builds from its command line before any method runs: the points of
// --at, the kernel and the functions as expressions evaluated per thread, and the checks that
// keep hostile input from becoming a silent wrong number (every expression finite on a grid;
// the Neumann series convergent when a fixed survival could not see it diverge).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "cli/expression.h"
#include "mc/integral_equation/problem.h"

namespace ruleta::cli {

// "0.1,0.5" (1-D), "0.1,0.2,0.5,0.5" (two 2-D points) or "0.1:0.2,0.5:0.5"; every coordinate
// in [0, 1]. UsageError naming --at otherwise.
std::vector<mc::integral_equation::Point> parse_points(const std::string& text, std::size_t dim);

// K(x, y) from an expression with slots x1..xD, y1..yD (one parser per thread).
struct ExpressionKernel {
  ThreadLocalExpression* expr;
  std::size_t dim;
  double operator()(std::span<const double> x, std::span<const double> y) const;
};

// g(x) or w(x) from an expression with slots x1..xD.
struct ExpressionFunction {
  ThreadLocalExpression* expr;
  double operator()(std::span<const double> x) const { return expr->local()(x); }
};

using ExpressionProblem =
    mc::integral_equation::FredholmProblem<ExpressionKernel, ExpressionFunction>;

// The kernel and the source are finite on a grid of interior points; else UsageError.
void check_finite(const ExpressionKernel& k, const ExpressionFunction& g, std::size_t dim);

// With a fixed survival probability the weights of a divergent series grow without the walks
// growing long, so neither the length cap nor weight overflow can catch it: UsageError unless
// the row norm ‖T‖∞ (mc/integral_equation/row_norm.h) is below 1.
void check_row_norm_for_fixed_survival(const ExpressionKernel& k, std::size_t dim);

// "f(0.1, 0.2)" for the text output.
std::string describe_point(const mc::integral_equation::Point& p, std::size_t dim);

}  // namespace ruleta::cli
