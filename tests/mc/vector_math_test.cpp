// mc::vmath: in vectorised loops (libmvec), within libmvec's documented 4 ulp of the exact value
// — checked here as ≤ 5 ulp from glibc's scalar functions (themselves < 1 ulp) over wide
// ranges; and exact where the functions are exact.
#include "mc/vector_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "mc/rng.h"
#include "mc/vector_clones.h"

namespace ruleta::mc {
namespace {

// Distance in units in the last place between two finite doubles of the same sign.
double ulps(double a, double b) {
  if (a == b) return 0.0;
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, 8);
  std::memcpy(&ib, &b, 8);
  if ((ia < 0) != (ib < 0)) return std::abs(a - b) / std::numeric_limits<double>::denorm_min();
  return static_cast<double>(ia > ib ? ia - ib : ib - ia);
}

// Applies fn to every x in a loop g++ vectorises at -O2 and above, compiled for AVX-512, AVX2
// and baseline x86-64 (the clone this CPU runs is the one the benchmarks run).
template <class Fn>
RULETA_VECTOR_CLONES std::vector<double> map_all(const std::vector<double>& x, Fn fn) {
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = fn(x[i]);
  return y;
}

template <class V, class S>
void expect_close(const char* name, double lo, double hi, V vector_fn, S scalar_fn) {
  RandomStream rng(7, 1);
  std::vector<double> x(100000);
  for (double& v : x) v = lo + (hi - lo) * rng.uniform53();
  const std::vector<double> y = map_all(x, vector_fn);
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double want = scalar_fn(x[i]);
    // Near a zero of the function compare absolutely, in ulps of 1 (cos near π/2 etc.).
    const double e = std::abs(want) < 1e-3
                         ? std::abs(y[i] - want) / std::numeric_limits<double>::epsilon()
                         : ulps(y[i], want);
    worst = std::max(worst, e);
  }
  EXPECT_LE(worst, 5.0) << name << " on [" << lo << ", " << hi << "]";
}

TEST(VectorMath, WithinFiveUlpOfTheScalarFunctions) {
  expect_close(
      "cos", -100.0, 100.0, [](double x) { return vmath::cos(x); },
      [](double x) { return std::cos(x); });
  expect_close(
      "sin", -100.0, 100.0, [](double x) { return vmath::sin(x); },
      [](double x) { return std::sin(x); });
  expect_close(
      "tan", -1.5, 1.5, [](double x) { return vmath::tan(x); },
      [](double x) { return std::tan(x); });
  expect_close(
      "exp", -700.0, 700.0, [](double x) { return vmath::exp(x); },
      [](double x) { return std::exp(x); });
  expect_close(
      "expm1", -5.0, 5.0, [](double x) { return vmath::expm1(x); },
      [](double x) { return std::expm1(x); });
  expect_close(
      "log", 1e-300, 1e300, [](double x) { return vmath::log(x); },
      [](double x) { return std::log(x); });
  expect_close(
      "log1p", -0.9, 10.0, [](double x) { return vmath::log1p(x); },
      [](double x) { return std::log1p(x); });
  expect_close(
      "atan", -50.0, 50.0, [](double x) { return vmath::atan(x); },
      [](double x) { return std::atan(x); });
  expect_close(
      "erf", -5.0, 5.0, [](double x) { return vmath::erf(x); },
      [](double x) { return std::erf(x); });
  expect_close(
      "tanh", -20.0, 20.0, [](double x) { return vmath::tanh(x); },
      [](double x) { return std::tanh(x); });
}

TEST(VectorMath, ExactValues) {
  const std::vector<double> zeros(64, 0.0);
  for (double v : map_all(zeros, [](double x) { return vmath::cos(x); })) EXPECT_EQ(v, 1.0);
  for (double v : map_all(zeros, [](double x) { return vmath::exp(x); })) EXPECT_EQ(v, 1.0);
  for (double v : map_all(zeros, [](double x) { return vmath::sin(x); })) EXPECT_EQ(v, 0.0);
  const std::vector<double> ones(64, 1.0);
  for (double v : map_all(ones, [](double x) { return vmath::log(x); })) EXPECT_EQ(v, 0.0);
  const std::vector<double> minus_inf(64, -std::numeric_limits<double>::infinity());
  for (double v : map_all(minus_inf, [](double x) { return vmath::exp(x); })) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace ruleta::mc
