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
  // Depth 0 (x_0 seen by the camera, n = 2): s = 1 only for a delta light, which s = 0 cannot hit.
  if (s == 1 && n == 2 && !path.delta_light) return false;
  return !path.vertices[s - 1].delta && !path.vertices[s].delta;
}

namespace {
// The recurrence over a number type: Linear (plain ratios, fast) or Log (log r: no overflow).
struct Linear {
  static constexpr double one = 1.0;
  // r·num/den; a zero numerator (a strategy with a zero density) gives 0 for good.
  static double times(double r, double num, double den) {
    return num == 0.0 ? 0.0 : r * (num / den);
  }
  static bool is_zero(double r) { return r == 0.0; }
  static double power(double r, double beta) {
    return beta == 1.0 ? r : (beta == 2.0 ? r * r : std::pow(r, beta));
  }
  // Far from the limits of double, so no intermediate ratio over- or underflowed.
  static bool safe(double r) { return r == 0.0 || (r < 1e200 && r > 1e-200); }
};
struct Log {
  static constexpr double one = 0.0;
  static double times(double log_r, double num, double den) {
    if (num == 0.0 || log_r == -kInf) return -kInf;
    if (den == 0.0 || log_r == kInf) return kInf;
    return log_r + std::log(num / den);
  }
  static bool is_zero(double log_r) { return log_r == -kInf; }
  static double power(double log_r, double beta) { return std::exp(beta * log_r); }
  static bool safe(double) { return true; }
};

// 1/Σ_j r_j^β over the allowed strategies, or −1 when a Linear ratio left the safe range.
template <class T>
double weight_sum(const MisPath& path, int s, double beta) {
  const auto& v = path.vertices;
  const int n = int(v.size());
  double sum = 1.0;  // r_s^β = 1
  bool ok = true;
  auto add = [&](int j, double r) {
    ok = ok && T::safe(r);
    if (T::is_zero(r) || !strategy_allowed(path, j)) return;
    sum += T::power(r, beta);
  };
  // Toward more light vertices: r_{j+1} = r_j p_{j+1}/p_j; p_2 is reached from p_0 directly, so
  // a zero pN (no next-event sample possible) does not poison the strategies beyond it.
  double r = T::one;
  int j = s;
  if (s == 0 && n >= 2) {
    add(1, T::times(T::one, path.pdf_nee, v[0].pdf_camera));
    if (n >= 3)
      add(2, r = T::times(T::one, path.pdf_origin * v[1].pdf_light,
                          v[0].pdf_camera * v[1].pdf_camera));
    j = 2;
  } else if (s == 1) {
    if (n >= 3)
      add(2,
          r = T::times(T::one, path.pdf_origin * v[1].pdf_light, path.pdf_nee * v[1].pdf_camera));
    j = 2;
  }
  for (; j + 1 <= n - 1; ++j) {
    r = T::times(r, v[j].pdf_light, v[j].pdf_camera);
    add(j + 1, r);
  }
  // Toward fewer: r_{j−1} = r_j p_{j−1}/p_j; p_1 and p_0 are reached from p_2 directly.
  if (s == 1) {
    add(0, T::times(T::one, v[0].pdf_camera, path.pdf_nee));
  } else if (s >= 2) {
    r = T::one;
    for (int k = s; k - 1 >= 2; --k) {
      r = T::times(r, v[k - 1].pdf_camera, v[k - 1].pdf_light);
      add(k - 1, r);
    }
    add(1, T::times(r, path.pdf_nee * v[1].pdf_camera, path.pdf_origin * v[1].pdf_light));
    add(0, T::times(r, v[0].pdf_camera * v[1].pdf_camera, path.pdf_origin * v[1].pdf_light));
  }
  return ok ? sum : -1.0;
}
}  // namespace

double strategy_weight(const MisPath& path, int s, const mc::mis::Heuristic& h) {
  if (!strategy_allowed(path, s)) return 0.0;
  const double beta = h.kind == mc::mis::Kind::balance ? 1.0 : h.parameter;
  // Plain ratios first; if any intermediate ratio came near the limits of double (long paths,
  // extreme densities), the same recurrence again on log r.
  double sum = weight_sum<Linear>(path, s, beta);
  if (!(sum > 0.0)) sum = weight_sum<Log>(path, s, beta);
  const double w = 1.0 / sum;
  return std::isfinite(w) ? w : 0.0;
}

}  // namespace ruleta::render::bdpt
