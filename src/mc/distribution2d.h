// Distribution2D: a piecewise-constant density on the rectangle [lower, upper] tabulated on an
// nu × nv grid, sampled as p(u, v) = p(v) · p(u | v) (pbrt's marginal / conditional scheme):
//   I_j    = ∫ f(u, v_j) du                    (row integrals)
//   p(v)   = I_j / Σ_k I_k Δv                  the marginal, a Distribution1D over rows
//   p(u|v) = f(u, v_j) / I_j                   one conditional Distribution1D per row
//   p(u,v) = f(u, v) / I,   I = ∫∫ f           per unit area of the rectangle
// u.y picks the row through the marginal, u.x the column through its conditional; the inverse
// is (P(u | v), P(v)). Used for environment-map importance sampling.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "mc/distribution1d.h"
#include "mc/vector.h"

namespace ruleta::mc {

struct Sample2D {
  Vec2 x;      // in [lower, upper)
  double pdf;  // per unit area, > 0
};

class Distribution2D {
 public:
  // f holds nu·nv values in rows of constant v: f[iv·nu + iu] (iu along x, iv along y).
  // Throws std::invalid_argument on a size mismatch, a negative / NaN / infinite value, an
  // empty or inverted rectangle, or an all-zero grid. All-zero rows are allowed (never sampled).
  Distribution2D(std::span<const double> f, std::size_t nu, std::size_t nv, Vec2 lower = {0.0, 0.0},
                 Vec2 upper = {1.0, 1.0});

  std::size_t nu() const { return nu_; }
  std::size_t nv() const { return conditional_.size(); }
  Vec2 lower() const { return lower_; }
  Vec2 upper() const { return upper_; }
  // I = ∫∫ f over the rectangle.
  double integral() const { return marginal_.integral(); }
  const Distribution1D& marginal() const { return marginal_; }
  const Distribution1D& conditional(std::size_t iv) const { return conditional_[iv]; }

  Sample2D sample(Vec2 u) const;
  // Per unit area; 0 outside the rectangle.
  double pdf(Vec2 x) const;
  // The u ∈ [0,1)² that sample maps to x.
  Vec2 invert(Vec2 x) const;

 private:
  std::size_t nu_;
  Vec2 lower_, upper_;
  std::vector<Distribution1D> conditional_;
  Distribution1D marginal_;
};

}  // namespace ruleta::mc
