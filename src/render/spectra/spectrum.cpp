#include "render/spectra/spectrum.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace ruleta::render::spectra {

PiecewiseLinearSpectrum::PiecewiseLinearSpectrum(std::span<const double> interleaved) {
  if (interleaved.size() % 2 != 0 || interleaved.size() < 4)
    throw std::invalid_argument("a sampled spectrum needs at least two (wavelength, value) pairs");
  for (std::size_t i = 0; i < interleaved.size(); i += 2) {
    const double l = interleaved[i], v = interleaved[i + 1];
    if (!std::isfinite(l) || !std::isfinite(v))
      throw std::invalid_argument("a sampled spectrum must be finite");
    if (!lambda_.empty() && !(l > lambda_.back()))
      throw std::invalid_argument("the wavelengths of a sampled spectrum must increase");
    lambda_.push_back(l);
    value_.push_back(v);
  }
}

double PiecewiseLinearSpectrum::eval(double nm, bool clamp) const {
  if (nm < lambda_.front()) return clamp ? value_.front() : 0.0;
  if (nm > lambda_.back()) return clamp ? value_.back() : 0.0;
  const auto it = std::upper_bound(lambda_.begin(), lambda_.end(), nm);
  const std::size_t i = std::min<std::size_t>(it - lambda_.begin(), lambda_.size() - 1) - 1;
  const double t = (nm - lambda_[i]) / (lambda_[i + 1] - lambda_[i]);
  return value_[i] + t * (value_[i + 1] - value_[i]);
}

double PiecewiseLinearSpectrum::min_value() const {
  return *std::min_element(value_.begin(), value_.end());
}

double planck(double nm, double kelvin) {
  if (!(kelvin > 0.0)) return 0.0;
  constexpr double c = 299792458.0, h = 6.62606957e-34, kb = 1.3806488e-23;
  const double l = nm * 1e-9;
  return (2.0 * h * c * c) / (std::pow(l, 5) * std::expm1((h * c) / (l * kb * kelvin)));
}

double normalized_blackbody(double nm, double kelvin) {
  const double peak_nm = 2.8977721e-3 / kelvin * 1e9;
  return planck(nm, kelvin) / planck(peak_nm, kelvin);
}

namespace {

double cie_y_sum() {
  static const double s = [] {
    double t = 0.0;
    for (double v : kCieY) t += v;
    return t;
  }();
  return s;
}

Xyz raw_xyz(const SpectrumFunction& s) {
  Xyz c;
  for (int i = 0; i < kCieSamples; ++i) {
    const double v = s(kCieFirstNm + i);
    c.x += kCieX[i] * v;
    c.y += kCieY[i] * v;
    c.z += kCieZ[i] * v;
  }
  return c;
}

struct Tables {
  std::map<std::string, PiecewiseLinearSpectrum, std::less<>> spectra;
  std::map<std::string, SpectrumRole, std::less<>> roles;
  double m[3][3];      // XYZ → linear sRGB
  double m_inv[3][3];  // linear sRGB → XYZ
  double wx, wy;
  double d65_y;  // Y of D65 (for albedo_to_rgb)
};

void invert3(const double a[3][3], double out[3][3]) {
  const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  const double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  const double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  out[0][0] = c00 / det;
  out[1][0] = c01 / det;
  out[2][0] = c02 / det;
  out[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / det;
  out[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / det;
  out[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / det;
  out[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / det;
  out[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / det;
  out[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / det;
}

const Tables& tables() {
  static const Tables t = [] {
    Tables r;
    for (const NamedSpectrumData& d : named_spectrum_data()) {
      r.spectra.emplace(std::string(d.name), PiecewiseLinearSpectrum(d.interleaved));
      r.roles.emplace(std::string(d.name), d.role);
    }
    const PiecewiseLinearSpectrum& d65 = r.spectra.at("stdillum-D65");
    const Xyz w = raw_xyz([&](double nm) { return d65(nm); });
    r.d65_y = w.y;
    r.wx = w.x / (w.x + w.y + w.z);
    r.wy = w.y / (w.x + w.y + w.z);
    // Columns: the primaries' XYZ (Y = 1), scaled so that they sum to the white (Y = 1).
    const double prim[3][2] = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};
    double p[3][3];
    for (int j = 0; j < 3; ++j) {
      const double x = prim[j][0], y = prim[j][1];
      p[0][j] = x / y;
      p[1][j] = 1.0;
      p[2][j] = (1.0 - x - y) / y;
    }
    double p_inv[3][3];
    invert3(p, p_inv);
    const double white[3] = {r.wx / r.wy, 1.0, (1.0 - r.wx - r.wy) / r.wy};
    for (int j = 0; j < 3; ++j) {
      const double s = p_inv[j][0] * white[0] + p_inv[j][1] * white[1] + p_inv[j][2] * white[2];
      for (int i = 0; i < 3; ++i) r.m_inv[i][j] = p[i][j] * s;
    }
    invert3(r.m_inv, r.m);
    return r;
  }();
  return t;
}

}  // namespace

Xyz spectrum_to_xyz(const SpectrumFunction& s) {
  const Xyz c = raw_xyz(s);
  const double n = cie_y_sum();
  return {c.x / n, c.y / n, c.z / n};
}

Rgb xyz_to_linear_srgb(const Xyz& c) {
  const auto& m = tables().m;
  return {m[0][0] * c.x + m[0][1] * c.y + m[0][2] * c.z,
          m[1][0] * c.x + m[1][1] * c.y + m[1][2] * c.z,
          m[2][0] * c.x + m[2][1] * c.y + m[2][2] * c.z};
}

Xyz linear_srgb_to_xyz(const Rgb& c) {
  const auto& m = tables().m_inv;
  return {m[0][0] * c.r + m[0][1] * c.g + m[0][2] * c.b,
          m[1][0] * c.r + m[1][1] * c.g + m[1][2] * c.b,
          m[2][0] * c.r + m[2][1] * c.g + m[2][2] * c.b};
}

double white_x() { return tables().wx; }
double white_y() { return tables().wy; }

Rgb illuminant_to_rgb(const SpectrumFunction& s) {
  const Xyz c = raw_xyz(s);
  if (!(c.y > 0.0) || !std::isfinite(c.x + c.y + c.z))
    throw std::invalid_argument("the emission spectrum has no luminance (Y = 0)");
  return xyz_to_linear_srgb({c.x / c.y, 1.0, c.z / c.y});
}

Rgb albedo_to_rgb(const SpectrumFunction& s) {
  const PiecewiseLinearSpectrum& d65 = tables().spectra.at("stdillum-D65");
  const Xyz c = raw_xyz([&](double nm) { return s(nm) * d65(nm); });
  const double n = tables().d65_y;
  return xyz_to_linear_srgb({c.x / n, c.y / n, c.z / n});
}

Rgb unbounded_to_rgb(const SpectrumFunction& s) {
  const Rgb c = albedo_to_rgb(s);
  return {std::max(0.0, c.r), std::max(0.0, c.g), std::max(0.0, c.b)};
}

std::optional<NamedSpectrum> find_named_spectrum(std::string_view name) {
  const Tables& t = tables();
  const auto it = t.spectra.find(name);
  if (it == t.spectra.end()) return std::nullopt;
  return NamedSpectrum{&it->second, t.roles.find(name)->second};
}

std::vector<std::string> named_spectrum_names() {
  std::vector<std::string> out;
  for (const NamedSpectrumData& d : named_spectrum_data()) out.emplace_back(d.name);
  return out;
}

std::vector<std::string> pbrt_only_spectrum_names() {
  static const char* const cameras[] = {
      "canon_eos_100d", "canon_eos_1dx_mkii", "canon_eos_200d",     "canon_eos_200d_mkii",
      "canon_eos_5d",   "canon_eos_5d_mkii",  "canon_eos_5d_mkiii", "canon_eos_5d_mkiv",
      "canon_eos_5ds",  "canon_eos_m",        "hasselblad_l1d_20c", "nikon_d810",
      "nikon_d850",     "sony_ilce_6400",     "sony_ilce_7m3",      "sony_ilce_7rm3",
      "sony_ilce_9"};
  std::vector<std::string> out;
  for (const char* c : cameras)
    for (const char* s : {"_r", "_g", "_b"}) out.push_back(std::string(c) + s);
  return out;
}

bool is_pbrt_only_spectrum(std::string_view name) {
  static const std::vector<std::string> names = pbrt_only_spectrum_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace ruleta::render::spectra
