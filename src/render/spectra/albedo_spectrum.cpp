#include "render/spectra/albedo_spectrum.h"

#include <algorithm>
#include <cmath>

#include "render/spectra/spectrum.h"

namespace ruleta::render::spectra {
namespace {

double sigmoid(double x) { return 0.5 + x / (2.0 * std::sqrt(1.0 + x * x)); }

Rgb rgb_of(const SigmoidSpectrum& s) {
  return albedo_to_rgb([&](double nm) { return s(nm); });
}

double residual_norm(const Rgb& r, const Rgb& target) {
  return std::max({std::abs(r.r - target.r), std::abs(r.g - target.g), std::abs(r.b - target.b)});
}

// Solves (JᵀJ + μ diag(JᵀJ)) δ = −Jᵀ r for the 3×3 system (Cramer's rule).
bool damped_step(const double J[3][3], const double r[3], double mu, double delta[3]) {
  double A[3][3], g[3];
  for (int i = 0; i < 3; ++i) {
    g[i] = 0.0;
    for (int k = 0; k < 3; ++k) g[i] -= J[k][i] * r[k];
    for (int j = 0; j < 3; ++j) {
      A[i][j] = 0.0;
      for (int k = 0; k < 3; ++k) A[i][j] += J[k][i] * J[k][j];
    }
  }
  for (int i = 0; i < 3; ++i) A[i][i] *= 1.0 + mu;
  const auto det = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(A);
  if (!(std::abs(d) > 1e-300)) return false;
  for (int k = 0; k < 3; ++k) {
    double M[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M[i][j] = j == k ? g[i] : A[i][j];
    delta[k] = det(M) / d;
  }
  return std::isfinite(delta[0]) && std::isfinite(delta[1]) && std::isfinite(delta[2]);
}

}  // namespace

double SigmoidSpectrum::operator()(double nm) const {
  const double t = (nm - 360.0) / 470.0;
  return sigmoid((c[0] * t + c[1]) * t + c[2]);
}

std::optional<SigmoidSpectrum> fit_albedo_spectrum(const Rgb& rgb) {
  SigmoidSpectrum s;
  Rgb r = rgb_of(s);
  double err = residual_norm(r, rgb), mu = 1e-3;
  for (int iteration = 0; iteration < 200 && err > 1e-9; ++iteration) {
    double J[3][3];  // ∂rgb_k/∂c_j by forward differences
    for (int j = 0; j < 3; ++j) {
      SigmoidSpectrum d = s;
      const double h = 1e-6 * std::max(1.0, std::abs(s.c[j]));
      d.c[j] += h;
      const Rgb rj = rgb_of(d);
      J[0][j] = (rj.r - r.r) / h;
      J[1][j] = (rj.g - r.g) / h;
      J[2][j] = (rj.b - r.b) / h;
    }
    const double res[3] = {r.r - rgb.r, r.g - rgb.g, r.b - rgb.b};
    bool improved = false;
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      double delta[3];
      if (!damped_step(J, res, mu, delta)) {
        mu *= 10.0;
        continue;
      }
      SigmoidSpectrum trial = s;
      for (int j = 0; j < 3; ++j) trial.c[j] += delta[j];
      const Rgb rt = rgb_of(trial);
      const double e = residual_norm(rt, rgb);
      if (e < err) {
        s = trial;
        r = rt;
        err = e;
        mu = std::max(mu * 0.1, 1e-12);
        improved = true;
      } else {
        mu *= 10.0;
      }
    }
    if (!improved) break;
  }
  if (!(err <= 1e-4)) return std::nullopt;
  return s;
}

std::vector<Rgb> albedo_powers(const Rgb& rgb, int count) {
  std::vector<Rgb> p;
  p.reserve(std::max(count, 0));
  const bool grey = rgb.r == rgb.g && rgb.g == rgb.b;
  const std::optional<SigmoidSpectrum> s = grey ? std::nullopt : fit_albedo_spectrum(rgb);
  Rgb power(1.0);
  for (int n = 0; n < count; ++n) {
    if (s && n > 1) {
      const Rgb c = albedo_to_rgb([&](double nm) { return std::pow((*s)(nm), n); });
      p.push_back({std::max(0.0, c.r), std::max(0.0, c.g), std::max(0.0, c.b)});
    } else {
      p.push_back(power);  // n = 0, 1: exactly 1 and rgb (the fit reproduces it within 1e−4)
    }
    power = power * rgb;
  }
  return p;
}

}  // namespace ruleta::render::spectra
