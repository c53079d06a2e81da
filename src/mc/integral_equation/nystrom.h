// nystrom: the deterministic reference solver (Nyström 1930; Atkinson 1997, ch. 4).
//
// Replace the integral by an n-point-per-axis Gauss–Legendre product rule (x_j, w_j) and ask
// the equation to hold at the nodes:
//   f_i − Σ_j w_j K(x_i, x_j) f_j = g(x_i),   i = 1..N (N = n^d),
// a dense N×N system (I − K W) f = g solved by LU with partial pivoting (Eigen). Between the
// nodes the Nyström interpolant uses the equation itself,
//   f_n(x) = g(x) + Σ_j w_j K(x, x_j) f_j,
// and functionals use the rule: ⟨w, f⟩ ≈ Σ_j w_j w(x_j) f_j. For smooth K and g the error falls
// like the quadrature error (spectrally); a kink on x = y (e.g. e^{−|x−y|}) makes it O(n^{−2}).
// Nyström needs only that 1 is not an eigenvalue of T, not that the Neumann series converge;
// a (numerically) singular system throws std::runtime_error.
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>

#include <Eigen/Dense>

#include "mc/integral_equation/gauss_legendre.h"
#include "mc/integral_equation/problem.h"

namespace ruleta::mc::integral_equation {

// Largest system nystrom() assembles (N = n^d unknowns, N² doubles of memory).
inline constexpr std::size_t max_nystrom_nodes = 4096;

// Solves a (I − K W) f = g, throwing std::runtime_error if `a` is numerically singular.
Eigen::VectorXd solve_nystrom_system(const Eigen::MatrixXd& a, const Eigen::VectorXd& g);

template <class Problem>
class NystromSolution {
 public:
  NystromSolution(const Problem& problem, std::size_t nodes_per_axis)
      : problem_(problem),
        rule_(tensor_gauss_legendre(problem.dim, nodes_per_axis, max_nystrom_nodes)) {
    const std::size_t n = rule_.size(), d = rule_.dim;
    Eigen::MatrixXd a(n, n);
    Eigen::VectorXd g(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::span<const double> xi(rule_.node(i), d);
      g(i) = problem_.source(xi);
      for (std::size_t j = 0; j < n; ++j)
        a(i, j) = (i == j ? 1.0 : 0.0) -
                  rule_.weights[j] * problem_.kernel(xi, std::span<const double>(rule_.node(j), d));
    }
    values_ = solve_nystrom_system(a, g);
  }

  // f_n(x) by Nyström interpolation.
  double operator()(std::span<const double> x) const {
    const std::size_t d = rule_.dim;
    double s = problem_.source(x);
    for (std::size_t j = 0; j < rule_.size(); ++j)
      s += rule_.weights[j] * problem_.kernel(x, std::span<const double>(rule_.node(j), d)) *
           values_(j);
    return s;
  }

  // ⟨w, f_n⟩ by the quadrature rule.
  template <PointFunction Weight>
  double functional(const Weight& weight) const {
    double s = 0.0;
    for (std::size_t j = 0; j < rule_.size(); ++j)
      s +=
          rule_.weights[j] * weight(std::span<const double>(rule_.node(j), rule_.dim)) * values_(j);
    return s;
  }

  const QuadratureRule& rule() const { return rule_; }
  const Eigen::VectorXd& values() const { return values_; }  // f at the nodes

 private:
  Problem problem_;
  QuadratureRule rule_;
  Eigen::VectorXd values_;
};

template <class Problem>
NystromSolution<Problem> nystrom(const Problem& problem, std::size_t nodes_per_axis) {
  check_dimension(problem.dim, "nystrom");
  return NystromSolution<Problem>(problem, nodes_per_axis);
}

}  // namespace ruleta::mc::integral_equation
