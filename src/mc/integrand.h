// The concepts estimators are written against.
//
// An Integrand maps a point x ∈ R^d (a span of d doubles) to f(x). A BatchedIntegrand maps a
// block of points to their values in one call:
//   void f(std::span<const double> xs, std::span<double> values)
// where xs holds values.size() points row-major (point i is xs[i·d, (i+1)·d)) and f writes
// f(point i) into values[i]. The batched form lets a vectorised integrand (SIMD math over the
// block, see vector_math.h), a muparser bulk evaluation or an expensive simulation amortise its
// per-call cost; the blocked estimators (crude, stratified, Latin hypercube, quasi-Monte Carlo,
// VEGAS, MISER) take either form (AnyIntegrand) and call evaluate_block() on their blocks, and
// give the same bits for a batched f as for the point form of the same function.
//
// A Technique is a sampling strategy over the same space: it maps u ∈ [0,1)^d to a point x and
// reports the density p(x) it drew x with, and can evaluate p at any x — what importance
// sampling needs (the first) and what multiple importance sampling needs (the second). All are
// template parameters of the estimators so that calls inline in the hot loop. Estimators call
// f from several threads at once: f must be safe to call concurrently (a const operator()).
#pragma once

#include <concepts>
#include <cstddef>
#include <span>

namespace ruleta::mc {

template <class F>
concept Integrand = requires(const F& f, std::span<const double> x) {
  { f(x) } -> std::convertible_to<double>;
};

template <class F>
concept BatchedIntegrand = requires(const F& f, std::span<const double> xs, std::span<double> v) {
  {f(xs, v)};
}
&&!Integrand<F>;

template <class F>
concept AnyIntegrand = Integrand<F> || BatchedIntegrand<F>;

// values[i] = f(point i) for the values.size() points stored row-major in xs (dimension dim).
template <AnyIntegrand F>
inline void evaluate_block(const F& f, std::size_t dim, std::span<const double> xs,
                           std::span<double> values) {
  if constexpr (Integrand<F>) {
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = static_cast<double>(f(xs.subspan(i * dim, dim)));
  } else {
    f(xs.first(values.size() * dim), values);
  }
}

template <class T>
concept Technique = requires(const T& t, std::span<const double> u, std::span<double> x,
                             std::span<const double> y) {
  { t.dim() } -> std::convertible_to<std::size_t>;
  // Writes x = T(u) and returns p(x) (in the Lebesgue measure of the domain).
  { t.sample(u, x) } -> std::convertible_to<double>;
  { t.pdf(y) } -> std::convertible_to<double>;
};

}  // namespace ruleta::mc
