// Elementary functions that vectorise: mc::vmath::cos(x) etc. are glibc's cos etc. for a single
// call, and inside a loop the compiler vectorises (g++ -O2 and above) they become calls of
// glibc's libmvec (AVX-512: 8 lanes, AVX2: 4, SSE2: 2) — ≈ 0.7 ns per cos here against 9.5 ns
// for the scalar one. Written for batched integrands (integrand.h): a loop over a block of
// points that calls vmath::exp vectorises, a loop that calls std::exp does not.
//
// How: a second C declaration of the same symbol (asm label) carrying GCC's simd attribute —
// what glibc's own <math.h> does for the standard names under -ffast-math, scoped here to these
// names so nothing else changes. libmvec's accuracy is within 4 ulp (glibc manual, "Errors in
// Math Functions"), against < 1 ulp for the scalar functions; which lanes take the vector path
// depends on the loop, and the AVX2 and AVX-512 variants may round differently, so a result is
// reproducible on one machine (any thread count) but may differ by an ulp between CPUs.
// On other platforms the names are the standard functions.
#pragma once

#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__GLIBC__)
#define RULETA_VMATH_DECLARE(name)                                                       \
  __attribute__((simd("notinbranch"), const, nothrow, leaf)) double ruleta_vmath_##name( \
      double) __asm__(#name);
extern "C" {
RULETA_VMATH_DECLARE(sin)
RULETA_VMATH_DECLARE(cos)
RULETA_VMATH_DECLARE(tan)
RULETA_VMATH_DECLARE(exp)
RULETA_VMATH_DECLARE(expm1)
RULETA_VMATH_DECLARE(log)
RULETA_VMATH_DECLARE(log1p)
RULETA_VMATH_DECLARE(atan)
RULETA_VMATH_DECLARE(erf)
RULETA_VMATH_DECLARE(tanh)
}
#undef RULETA_VMATH_DECLARE
#define RULETA_VMATH_DEFINE(name) \
  inline double name(double x) { return ruleta_vmath_##name(x); }
#else
#define RULETA_VMATH_DEFINE(name) \
  inline double name(double x) { return std::name(x); }
#endif

namespace ruleta::mc::vmath {
RULETA_VMATH_DEFINE(sin)
RULETA_VMATH_DEFINE(cos)
RULETA_VMATH_DEFINE(tan)
RULETA_VMATH_DEFINE(exp)
RULETA_VMATH_DEFINE(expm1)
RULETA_VMATH_DEFINE(log)
RULETA_VMATH_DEFINE(log1p)
RULETA_VMATH_DEFINE(atan)
RULETA_VMATH_DEFINE(erf)
RULETA_VMATH_DEFINE(tanh)
}  // namespace ruleta::mc::vmath

#undef RULETA_VMATH_DEFINE
