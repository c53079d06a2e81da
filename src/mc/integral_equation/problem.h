// FredholmProblem: an integral equation of the second kind on the unit cube D = [0,1]^d,
//
//   f(x) = g(x) + ∫_D K(x, y) f(y) dy          (T f)(x) := ∫_D K(x, y) f(y) dy,
//
// given by its kernel K, its source g, the dimension d ∈ {1, 2, 3} and a transition sampler
// that proposes the next vertex y of a random walk given the current one x, with density
// p(y | x) over dy (Lebesgue measure on D). The default transition is uniform, p ≡ 1.
//
// Kernel and source are template parameters so that the walk's inner loop inlines them:
//   kernel(std::span<const double> x, std::span<const double> y) -> double
//   source(std::span<const double> x) -> double
// A transition offers, side by side (same measure, dy):
//   sample(x, rng, y) -> p(y | x)   writes y, returns its density
//   pdf(x, y)         -> p(y | x)
// A transition may also offer survival(x) ∈ [0, 1] (subcritical.h): the probability that a
// walk at x goes on, used by the subcritical Russian roulette.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

#include "mc/rng.h"

namespace ruleta::mc::integral_equation {

inline constexpr std::size_t max_dim = 3;

// A point of D; only its first `dim` coordinates are used.
using Point = std::array<double, max_dim>;

inline std::span<const double> coords(const Point& p, std::size_t dim) { return {p.data(), dim}; }
inline std::span<double> coords(Point& p, std::size_t dim) { return {p.data(), dim}; }

template <class K>
concept KernelFunction = requires(const K& k, std::span<const double> x,
                                  std::span<const double> y) {
  { k(x, y) } -> std::convertible_to<double>;
};

template <class G>
concept PointFunction = requires(const G& g, std::span<const double> x) {
  { g(x) } -> std::convertible_to<double>;
};

template <class T>
concept TransitionSampler = requires(const T& t, std::span<const double> x, std::span<double> y,
                                     std::span<const double> yc, RandomStream& rng) {
  { t.sample(x, rng, y) } -> std::convertible_to<double>;
  { t.pdf(x, yc) } -> std::convertible_to<double>;
};

// A transition with a state-dependent survival probability (the subcritical roulette).
template <class T>
concept SubcriticalTransition = TransitionSampler<T> &&
    requires(const T& t, std::span<const double> x) {
  { t.survival(x) } -> std::convertible_to<double>;
};

// y ~ U(D): p(y | x) = 1.
struct UniformTransition {
  double sample(std::span<const double>, RandomStream& rng, std::span<double> y) const {
    for (double& c : y) c = rng.uniform();
    return 1.0;
  }
  double pdf(std::span<const double>, std::span<const double>) const { return 1.0; }
};

template <KernelFunction Kernel, PointFunction Source,
          TransitionSampler Transition = UniformTransition>
struct FredholmProblem {
  Kernel kernel;
  Source source;
  std::size_t dim = 1;
  Transition transition{};
};

// Deduction from braced initialisers: C++20 deduces aggregates itself (P1816), but clang 14
// does not implement that yet.
template <class Kernel, class Source>
FredholmProblem(Kernel, Source, std::size_t) -> FredholmProblem<Kernel, Source>;
template <class Kernel, class Source, class Transition>
FredholmProblem(Kernel, Source, std::size_t, Transition)
    -> FredholmProblem<Kernel, Source, Transition>;

// Throws std::invalid_argument unless dim ∈ {1, 2, 3}.
inline void check_dimension(std::size_t dim, const char* who) {
  if (dim < 1 || dim > max_dim)
    throw std::invalid_argument(std::string(who) + ": dimension must be 1, 2 or 3, got " +
                                std::to_string(dim));
}

// Throws std::invalid_argument unless x has dim coordinates, all in [0, 1].
inline void check_point(std::span<const double> x, std::size_t dim, const char* who) {
  if (x.size() != dim)
    throw std::invalid_argument(std::string(who) + ": point has " + std::to_string(x.size()) +
                                " coordinates, the problem has dimension " + std::to_string(dim));
  for (double c : x)
    if (!(c >= 0.0 && c <= 1.0))
      throw std::invalid_argument(std::string(who) + ": point coordinate " + std::to_string(c) +
                                  " is outside the domain [0, 1]");
}

inline Point to_point(std::span<const double> x) {
  Point p{};
  for (std::size_t i = 0; i < x.size() && i < max_dim; ++i) p[i] = x[i];
  return p;
}

// The same problem with another transition sampler.
template <class Problem, TransitionSampler Transition>
auto with_transition(const Problem& problem, Transition transition) {
  return FredholmProblem<decltype(problem.kernel), decltype(problem.source), Transition>{
      problem.kernel, problem.source, problem.dim, std::move(transition)};
}

// K*(x, y) = K(y, x): the kernel of the adjoint operator T*.
template <KernelFunction Kernel>
struct Transposed {
  Kernel kernel;
  double operator()(std::span<const double> x, std::span<const double> y) const {
    return kernel(y, x);
  }
};

}  // namespace ruleta::mc::integral_equation
