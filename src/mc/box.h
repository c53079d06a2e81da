// Box: the integration domain [a₁,b₁] × … × [a_d,b_d]. Samplers work on [0,1)^d; the box maps
// u ↦ a + (b − a)·u with constant Jacobian vol = Π(bᵢ − aᵢ), so a uniform point has pdf 1/vol.
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace ruleta::mc {

class Box {
 public:
  // The unit cube [0,1]^d.
  explicit Box(std::size_t dim) : lower_(dim, 0.0), upper_(dim, 1.0) { check(); }
  Box(std::vector<double> lower, std::vector<double> upper)
      : lower_(std::move(lower)), upper_(std::move(upper)) {
    check();
  }

  std::size_t dim() const { return lower_.size(); }
  double lower(std::size_t i) const { return lower_[i]; }
  double upper(std::size_t i) const { return upper_[i]; }
  double width(std::size_t i) const { return upper_[i] - lower_[i]; }
  double volume() const {
    double v = 1.0;
    for (std::size_t i = 0; i < dim(); ++i) v *= width(i);
    return v;
  }

  // x = a + (b − a)·u, componentwise.
  void map(std::span<const double> u, std::span<double> x) const {
    for (std::size_t i = 0; i < dim(); ++i) x[i] = lower_[i] + (upper_[i] - lower_[i]) * u[i];
  }
  // In place. On the unit cube 0 + 1·u = u exactly, so the loop is skipped (hot paths).
  void map(std::span<double> ux) const {
    if (unit_) return;
    for (std::size_t i = 0; i < dim(); ++i) ux[i] = lower_[i] + (upper_[i] - lower_[i]) * ux[i];
  }
  bool is_unit_cube() const { return unit_; }

 private:
  void check() {
    if (lower_.empty()) throw std::invalid_argument("box: dimension must be at least 1");
    if (lower_.size() != upper_.size())
      throw std::invalid_argument("box: lower and upper bounds differ in dimension");
    for (std::size_t i = 0; i < lower_.size(); ++i)
      if (!(upper_[i] > lower_[i]))
        throw std::invalid_argument("box: upper bound must exceed lower bound in dimension " +
                                    std::to_string(i + 1));
    unit_ = true;
    for (std::size_t i = 0; i < lower_.size(); ++i)
      unit_ = unit_ && lower_[i] == 0.0 && upper_[i] == 1.0;
  }

  std::vector<double> lower_, upper_;
  bool unit_ = false;
};

}  // namespace ruleta::mc
