// Region means with error bars from independent replicate renders (seeds seed0, seed0 + 1, …):
// what the light-tracing and BDPT tests need, since splats carry no per-pixel variance. The
// replicate means are i.i.d., so (mean − μ)/se follows Student's t with R − 1 degrees of freedom.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "mc/statistics.h"
#include "render/render_scene_util.h"

namespace ruleta::test {

struct ReplicateRegions {
  std::vector<double> mean, standard_error;  // gx·gy regions (row-major), then the whole image
  int replicates = 0;
};

inline ReplicateRegions replicate_regions(const render::Scene& scene, const std::string& integrator,
                                          const render::IntegratorSettings& settings, int spp,
                                          int replicates, int gx, int gy, std::uint64_t seed0 = 100,
                                          const std::vector<char>* mask = nullptr) {
  const int w = scene.camera->width(), h = scene.camera->height();
  const std::size_t m = std::size_t(gx * gy + 1);
  std::vector<double> sum(m, 0.0), sum2(m, 0.0);
  for (int r = 0; r < replicates; ++r) {
    const auto out = render_scene(scene, integrator, spp, settings, seed0 + std::uint64_t(r));
    const auto img = out.film->image();
    std::vector<double> reg(m, 0.0), count(m, 0.0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (mask && !(*mask)[std::size_t(y) * w + x]) continue;
        const std::size_t i = 3 * (std::size_t(y) * w + x);
        const double v = (img[i] + img[i + 1] + img[i + 2]) / 3.0;
        const std::size_t k = std::size_t((y * gy / h) * gx + x * gx / w);
        reg[k] += v, count[k] += 1;
        reg[m - 1] += v, count[m - 1] += 1;
      }
    for (std::size_t j = 0; j < m; ++j) reg[j] = count[j] > 0 ? reg[j] / count[j] : std::nan("");
    for (std::size_t j = 0; j < m; ++j) sum[j] += reg[j], sum2[j] += reg[j] * reg[j];
  }
  ReplicateRegions out;
  out.replicates = replicates;
  for (std::size_t j = 0; j < m; ++j) {
    const double mean = sum[j] / replicates;
    const double var = std::max(0.0, (sum2[j] - replicates * mean * mean) / (replicates - 1));
    out.mean.push_back(mean);
    out.standard_error.push_back(std::sqrt(var / replicates));
  }
  return out;
}

// Two-sided critical value for `tests` comparisons of two replicate estimates at a total
// false-alarm rate `alpha` (Bonferroni), using the smaller degrees of freedom (conservative
// for Welch's t).
inline double replicate_critical_value(double alpha, int tests, int replicates_a,
                                       int replicates_b) {
  const double dof = std::min(replicates_a, replicates_b) - 1;
  return mc::student_t_quantile(1.0 - alpha / (2.0 * tests), dof);
}

}  // namespace ruleta::test
