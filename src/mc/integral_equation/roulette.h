// Russian roulette for random walks (Kahn 1956; Spanier & Gelbard 1969, §2.6).
//
// At each vertex a walk goes on with probability s and stops otherwise; a walk that goes on
// divides its weight by s, so every term keeps its expectation: E[1{U < s} W / s] = W. Three
// choices of s:
//   weight       s = min(1, |W'|) where W' is the weight after the step — walks whose
//                weight has fallen below 1 are thinned, survivors carry weight ±1 (the
//                throughput-based roulette of a path tracer);
//   fixed        s = P, a constant in (0, 1];
//   subcritical  s = P(x) = ∫ K(x, y) dy, with y drawn from K(x, ·)/P(x), so that the weight
//                stays (close to) 1: the "analog" walk of a subcritical kernel K ≥ 0
//                (needs a SubcriticalTransition, see subcritical.h).
// Walks are capped at max_length steps; a walk that reaches the cap, or whose weight
// overflows, means the Neumann series does not converge (‖T‖ ≥ 1) and is reported as
// DivergenceError instead of looping forever.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace ruleta::mc::integral_equation {

struct Roulette {
  enum class Kind { weight, fixed, subcritical };
  Kind kind = Kind::weight;
  double probability = 0.5;  // the survival P of Kind::fixed

  static Roulette from_weight() { return {Kind::weight, 1.0}; }
  static Roulette fixed(double p) { return {Kind::fixed, p}; }
  static Roulette subcritical() { return {Kind::subcritical, 1.0}; }

  // Throws std::invalid_argument on a fixed probability outside (0, 1].
  void check() const {
    if (kind == Kind::fixed && !(probability > 0.0 && probability <= 1.0))
      throw std::invalid_argument("roulette: survival probability must be in (0, 1], got " +
                                  std::to_string(probability));
  }
};

inline const char* name(Roulette::Kind kind) {
  switch (kind) {
    case Roulette::Kind::weight:
      return "weight";
    case Roulette::Kind::fixed:
      return "fixed";
    case Roulette::Kind::subcritical:
      return "subcritical";
  }
  return "?";
}

struct WalkOptions {
  Roulette roulette{};
  std::uint64_t max_length = 1'000'000;  // steps per walk before DivergenceError
};

// The Neumann series of the problem does not converge (or a walk never ended).
struct DivergenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void throw_walk_cap(std::uint64_t cap) {
  // A convergent series can get here too: with ||T|| = 1 − ε walks last about 1/ε steps.
  throw DivergenceError(
      "random walk exceeded " + std::to_string(cap) +
      " steps: the Neumann series of this kernel does not converge, or too slowly "
      "for walks of that length (||T|| >= 1, or within about 1e-5 of it?)");
}

[[noreturn]] inline void throw_weight_overflow(std::uint64_t step) {
  throw DivergenceError("random walk weight overflowed after " + std::to_string(step) +
                        " steps: the Neumann series of this kernel does not converge "
                        "(||T|| >= 1?)");
}

}  // namespace ruleta::mc::integral_equation
