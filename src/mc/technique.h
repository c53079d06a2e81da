// Sampling techniques (see integrand.h for the concept): a sampler with its density, side by
// side. Each technique here has a chi-square test of sample() against pdf() in
// tests/mc/technique_test.cpp.
#pragma once

#include <cmath>
#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "mc/box.h"
#include "mc/distribution1d.h"

namespace ruleta::mc {

// A technique over one axis (what ProductTechnique combines).
template <class T>
concept Technique1D = requires(const T& t, std::span<const double> u, std::span<double> x) {
  { t.sample(u, x) } -> std::convertible_to<double>;
  { t.pdf(u) } -> std::convertible_to<double>;
};

// Uniform density 1/vol on a box.
class UniformTechnique {
 public:
  explicit UniformTechnique(Box box) : box_(std::move(box)), density_(1.0 / box_.volume()) {}
  std::size_t dim() const { return box_.dim(); }
  double sample(std::span<const double> u, std::span<double> x) const {
    box_.map(u, x);
    return density_;
  }
  double pdf(std::span<const double> x) const {
    for (std::size_t k = 0; k < box_.dim(); ++k)
      if (x[k] < box_.lower(k) || x[k] > box_.upper(k)) return 0.0;
    return density_;
  }

 private:
  Box box_;
  double density_;
};

// A 1-D density p given together with its inverse CDF: x = P⁻¹(u), pdf p(x).
// (The analytic form of importance sampling; `Pdf` and `InverseCdf` are callables double→double.)
template <class Pdf, class InverseCdf>
class InverseCdfTechnique {
 public:
  InverseCdfTechnique(Pdf pdf, InverseCdf inverse_cdf)
      : pdf_(std::move(pdf)), inverse_cdf_(std::move(inverse_cdf)) {}
  std::size_t dim() const { return 1; }
  double sample(std::span<const double> u, std::span<double> x) const {
    x[0] = inverse_cdf_(u[0]);
    return pdf_(x[0]);
  }
  double pdf(std::span<const double> x) const { return pdf_(x[0]); }

 private:
  Pdf pdf_;
  InverseCdf inverse_cdf_;
};

// Importance sampling from a user function tabulated on n equal cells of [a, b]: the density
// is the piecewise-constant p(x) = f̄_k / ∫ f̄ on cell k (f̄_k = f at the cell midpoint), drawn by
// the inverse CDF of Distribution1D. It is exactly the density the samples follow, so the
// estimator stays unbiased even where the table only approximates the user's function.
class TabulatedTechnique {
 public:
  template <class F>
  TabulatedTechnique(const F& f, double a, double b, std::size_t cells)
      : table_(tabulate(f, a, b, cells)) {}
  explicit TabulatedTechnique(Distribution1D table)
      : table_(std::make_shared<const Distribution1D>(std::move(table))) {}
  std::size_t dim() const { return 1; }
  double sample(std::span<const double> u, std::span<double> x) const {
    const auto s = table_->sample_continuous(u[0]);
    x[0] = s.x;
    return s.pdf;
  }
  double pdf(std::span<const double> x) const { return table_->pdf(x[0]); }
  const Distribution1D& table() const { return *table_; }

 private:
  template <class F>
  static std::shared_ptr<const Distribution1D> tabulate(const F& f, double a, double b,
                                                        std::size_t cells) {
    if (cells == 0) throw std::invalid_argument("tabulated technique: need at least one cell");
    std::vector<double> values(cells);
    for (std::size_t k = 0; k < cells; ++k)
      values[k] = f(a + (b - a) * (double(k) + 0.5) / double(cells));
    return std::make_shared<const Distribution1D>(std::move(values), a, b);
  }
  std::shared_ptr<const Distribution1D> table_;
};

// A product of 1-D techniques, one per axis: p(x) = Π_k p_k(x_k) — importance sampling in any
// dimension from separable densities.
template <Technique1D T>
class ProductTechnique {
 public:
  explicit ProductTechnique(std::vector<T> axes) : axes_(std::move(axes)) {
    if (axes_.empty()) throw std::invalid_argument("product technique: no axes");
  }
  std::size_t dim() const { return axes_.size(); }
  double sample(std::span<const double> u, std::span<double> x) const {
    double p = 1.0;
    for (std::size_t k = 0; k < axes_.size(); ++k)
      p *= axes_[k].sample(u.subspan(k, 1), x.subspan(k, 1));
    return p;
  }
  double pdf(std::span<const double> x) const {
    double p = 1.0;
    for (std::size_t k = 0; k < axes_.size() && p > 0.0; ++k) p *= axes_[k].pdf(x.subspan(k, 1));
    return p;
  }

 private:
  std::vector<T> axes_;
};

}  // namespace ruleta::mc
