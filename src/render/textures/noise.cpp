#include "render/textures/noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ruleta::render {

namespace {

// Perlin's permutation of 0–255 (Perlin 2002, "Improving Noise", SIGGRAPH 2002).
constexpr std::uint8_t kPermutation[256] = {
    151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,  103,
    30,  69,  142, 8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,  0,   26,
    197, 62,  94,  252, 219, 203, 117, 35,  11,  32,  57,  177, 33,  88,  237, 149, 56,  87,  174,
    20,  125, 136, 171, 168, 68,  175, 74,  165, 71,  134, 139, 48,  27,  166, 77,  146, 158, 231,
    83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,  55,  46,  245, 40,  244, 102, 143,
    54,  65,  25,  63,  161, 1,   216, 80,  73,  209, 76,  132, 187, 208, 89,  18,  169, 200, 196,
    135, 130, 116, 188, 159, 86,  164, 100, 109, 198, 173, 186, 3,   64,  52,  217, 226, 250, 124,
    123, 5,   202, 38,  147, 118, 126, 255, 82,  85,  212, 207, 206, 59,  227, 47,  16,  58,  17,
    182, 189, 28,  42,  223, 183, 170, 213, 119, 248, 152, 2,   44,  154, 163, 70,  221, 153, 101,
    155, 167, 43,  172, 9,   129, 22,  39,  253, 19,  98,  108, 110, 79,  113, 224, 232, 178, 185,
    112, 104, 218, 246, 97,  228, 251, 34,  242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,
    51,  145, 235, 249, 14,  239, 107, 49,  192, 214, 31,  181, 199, 106, 157, 184, 84,  204, 176,
    115, 121, 50,  45,  127, 4,   150, 254, 138, 236, 205, 93,  222, 114, 67,  29,  24,  72,  243,
    141, 128, 195, 78,  66,  215, 61,  156, 180,
};

int perm(long long i) { return kPermutation[i & 255]; }

// g_h·d for gradient index h (0–15): pbrt-v4's rule, h picks two of (±dx, ±dy, ±dz).
double gradient(int h, double dx, double dy, double dz) {
  const bool twelve_or_thirteen = h == 12 || h == 13;
  const double a = (h < 8 || twelve_or_thirteen) ? dx : dy;
  const double b = (h < 4 || twelve_or_thirteen) ? dy : dz;
  return ((h & 1) ? -a : a) + ((h & 2) ? -b : b);
}

// w(t) = 6t⁵ − 15t⁴ + 10t³ (Perlin 2002): w(0) = 0, w(1) = 1, w′ and w″ vanish at both ends.
double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

double lerp(double t, double a, double b) { return a + t * (b - a); }

// Octaves the footprint allows: n of noise.h.
double octave_count(Vec3 dpdx, Vec3 dpdy, int octaves) {
  const double len2 = std::max(length_squared(dpdx), length_squared(dpdy));
  const double n = -1.0 - 0.5 * std::log2(len2);
  if (std::isnan(n)) return 0.0;
  return std::clamp(n, 0.0, double(std::max(octaves, 0)));
}

}  // namespace

double perlin_noise(Vec3 p) {
  // fmod keeps the cell index within 2^30, so the offsets below stay exact.
  const double x = std::fmod(p.x, 0x1p30), y = std::fmod(p.y, 0x1p30), z = std::fmod(p.z, 0x1p30);
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return 0.0;
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const long long ix = (long long)fx, iy = (long long)fy, iz = (long long)fz;
  const double dx = x - fx, dy = y - fy, dz = z - fz;
  const auto corner = [&](int i, int j, int k) {
    const int h = perm(perm(perm(ix + i) + iy + j) + iz + k) & 15;
    return gradient(h, dx - i, dy - j, dz - k);
  };
  const double wx = fade(dx), wy = fade(dy), wz = fade(dz);
  const double y0 = lerp(wy, lerp(wx, corner(0, 0, 0), corner(1, 0, 0)),
                         lerp(wx, corner(0, 1, 0), corner(1, 1, 0)));
  const double y1 = lerp(wy, lerp(wx, corner(0, 0, 1), corner(1, 0, 1)),
                         lerp(wx, corner(0, 1, 1), corner(1, 1, 1)));
  return lerp(wz, y0, y1);
}

double smooth_step(double x, double a, double b) {
  if (a == b) return x < a ? 0.0 : 1.0;
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double fbm(Vec3 p, Vec3 dpdx, Vec3 dpdy, double omega, int octaves) {
  const double n = octave_count(dpdx, dpdy, octaves);
  const int whole = int(std::floor(n));
  double sum = 0.0, lambda = 1.0, o = 1.0;
  for (int i = 0; i < whole; ++i, lambda *= 1.99, o *= omega) sum += o * perlin_noise(p * lambda);
  return sum + o * smooth_step(n - whole, 0.3, 0.7) * perlin_noise(p * lambda);
}

double turbulence(Vec3 p, Vec3 dpdx, Vec3 dpdy, double omega, int octaves) {
  const double n = octave_count(dpdx, dpdy, octaves);
  const int whole = int(std::floor(n));
  double sum = 0.0, lambda = 1.0, o = 1.0;
  for (int i = 0; i < whole; ++i, lambda *= 1.99, o *= omega)
    sum += o * std::abs(perlin_noise(p * lambda));
  sum += o * lerp(smooth_step(n - whole, 0.3, 0.7), 0.2, std::abs(perlin_noise(p * lambda)));
  for (int i = whole; i < octaves; ++i, o *= omega) sum += o * 0.2;
  return sum;
}

}  // namespace ruleta::render
