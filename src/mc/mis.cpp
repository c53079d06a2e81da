#include "mc/mis.h"

#include <algorithm>
#include <limits>
#include <optional>

namespace ruleta::mc::mis {

namespace {

// Delta techniques (q = ∞): when any q is infinite, the infinite ones share the weight equally
// and the finite ones get 0 — the limit of every heuristic below as those densities grow.
// Nothing when every q is finite.
std::optional<double> infinite_share(std::size_t i, std::span<const double> q) {
  std::size_t infinite = 0;
  for (double v : q) infinite += std::isinf(v);
  if (infinite == 0) return std::nullopt;
  return std::isinf(q[i]) ? 1.0 / static_cast<double>(infinite) : 0.0;
}

// q_i / Σ_{q_k ≥ threshold} q_k for q_i ≥ threshold (finite q, some positive), scaled by the
// largest q when the plain sum overflows.
double share_of_sum(std::size_t i, std::span<const double> q, double threshold) {
  if (q[i] < threshold) return 0.0;
  double s = 0.0;
  for (double v : q)
    if (v >= threshold) s += v;
  if (s < std::numeric_limits<double>::infinity()) return s > 0.0 ? q[i] / s : 0.0;
  const double m = *std::max_element(q.begin(), q.end());
  s = 0.0;
  for (double v : q)
    if (v >= threshold) s += v / m;
  return (q[i] / m) / s;
}

}  // namespace

double Heuristic::weight(std::size_t i, std::span<const double> q,
                         std::span<const double> share) const {
  const std::size_t k = q.size();
  if (kind == Kind::average) return share[i];
  if (kind == Kind::maximum) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < k; ++j)
      if (q[j] > q[best]) best = j;
    return (q[best] > 0.0 && i == best) ? 1.0 : 0.0;
  }
  if (const auto w = infinite_share(i, q)) return *w;
  double m = 0.0;
  for (double v : q) m = std::max(m, v);
  if (!(m > 0.0)) return 0.0;
  switch (kind) {
    case Kind::balance:
      return share_of_sum(i, q, 0.0);
    case Kind::power: {
      // (q_i/m)^β / Σ (q_k/m)^β: no overflow for large β or large densities.
      double s = 0.0;
      for (double v : q) s += std::pow(v / m, parameter);
      return std::pow(q[i] / m, parameter) / s;
    }
    case Kind::cutoff:
      return share_of_sum(i, q, parameter * m);
    default:
      return 0.0;
  }
}

Heuristic parse_heuristic(std::string_view name, double parameter) {
  if (name == "average") return average();
  if (name == "maximum") return maximum();
  if (name == "balance") return balance();
  if (name == "power") {
    if (!(parameter > 0.0) || !std::isfinite(parameter))
      throw std::invalid_argument("power heuristic: beta must be positive and finite");
    return power(parameter);
  }
  if (name == "cutoff") {
    if (!(parameter >= 0.0 && parameter <= 1.0))
      throw std::invalid_argument("cutoff heuristic: alpha must lie in [0, 1]");
    return cutoff(parameter);
  }
  throw std::invalid_argument("unknown heuristic '" + std::string(name) +
                              "' (expected average, maximum, balance, power or cutoff)");
}

std::string_view name(Kind kind) {
  switch (kind) {
    case Kind::average:
      return "average";
    case Kind::maximum:
      return "maximum";
    case Kind::balance:
      return "balance";
    case Kind::power:
      return "power";
    case Kind::cutoff:
      return "cutoff";
  }
  return "?";
}

}  // namespace ruleta::mc::mis
