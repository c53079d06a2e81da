#include "render/integrators/bdpt_mis.h"

#include <cmath>
#include <limits>

namespace ruleta::render::bdpt {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool strategy_allowed(const MisPath& path, int s) {
  const int n = int(path.vertices.size());
  if (s < 0 || s > n - 1) return false;
  if (path.max_light_vertices >= 0 && s > path.max_light_vertices) return false;
  if (s == 0) return !path.delta_light;
  if (path.light_at_infinity && s >= 2) return false;
  return !path.vertices[s - 1].delta && !path.vertices[s].delta;
}

namespace {
// log r + log(num/den). A zero numerator (a strategy with a zero density) gives −∞ for good;
// a zero denominator (which the strategy that made the path cannot have) gives +∞.
inline double times(double log_r, double num, double den) {
  if (num == 0.0 || log_r == -kInf) return -kInf;
  if (den == 0.0 || log_r == kInf) return kInf;
  return log_r + std::log(num / den);
}
}  // namespace

double strategy_weight(const MisPath& path, int s, const mc::mis::Heuristic& h) {
  const auto& v = path.vertices;
  const int n = int(v.size());
  if (!strategy_allowed(path, s)) return 0.0;
  const double beta = h.kind == mc::mis::Kind::balance ? 1.0 : h.parameter;
  // Ratios r_j = p_j/p_s are carried as logarithms: no product of densities over a long path
  // can overflow or underflow; only r_j^β itself is formed, and a huge one gives weight 0.
  double sum = 1.0;  // r_s^β = 1
  auto add = [&](int j, double log_r) {
    if (log_r == -kInf || !strategy_allowed(path, j)) return;
    sum += std::exp(beta * log_r);
  };
  // Toward more light vertices: r_{j+1} = r_j p_{j+1}/p_j; p_2 is reached from p_0 directly, so
  // a zero pN (no next-event sample possible) does not poison the strategies beyond it.
  double r = 0.0;
  int j = s;
  if (s == 0 && n >= 2) {
    add(1, times(0.0, path.pdf_nee, v[0].pdf_camera));
    if (n >= 3) add(2, r = times(0.0, path.pdf_origin * v[1].pdf_light, v[0].pdf_camera * v[1].pdf_camera));
    j = 2;
  } else if (s == 1) {
    if (n >= 3) add(2, r = times(0.0, path.pdf_origin * v[1].pdf_light, path.pdf_nee * v[1].pdf_camera));
    j = 2;
  }
  for (; j + 1 <= n - 1; ++j) {
    r = times(r, v[j].pdf_light, v[j].pdf_camera);
    add(j + 1, r);
  }
  // Toward fewer: r_{j−1} = r_j p_{j−1}/p_j; p_1 and p_0 are reached from p_2 directly.
  if (s == 1) {
    add(0, times(0.0, v[0].pdf_camera, path.pdf_nee));
  } else if (s >= 2) {
    r = 0.0;
    for (int k = s; k - 1 >= 2; --k) {
      r = times(r, v[k - 1].pdf_camera, v[k - 1].pdf_light);
      add(k - 1, r);
    }
    // Now r = log r_2.
    add(1, times(r, path.pdf_nee * v[1].pdf_camera, path.pdf_origin * v[1].pdf_light));
    add(0, times(r, v[0].pdf_camera * v[1].pdf_camera, path.pdf_origin * v[1].pdf_light));
  }
  const double w = 1.0 / sum;
  return std::isfinite(w) ? w : 0.0;
}

}  // namespace ruleta::render::bdpt
