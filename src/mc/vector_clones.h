// RULETA_VECTOR_CLONES: function multiversioning for block loops (on definitions in .cpp files).
// The build targets baseline x86-64, so such a loop is also compiled for AVX2 and AVX-512
// (x86-64-v4: 8 lanes of 64 bits, 64-bit multiplies, unsigned conversions) and the best clone
// the CPU supports is picked once, at load time (GNU ifunc). Every clone does the same integer
// and IEEE-754 operations, so the values never depend on the CPU — provided the loop does not
// leave a choice: g++ (default -ffp-contract=fast) may fuse a·b + c into one FMA in the AVX2
// and AVX-512 clones but not in the baseline one, so a cloned loop must not compute a·b + c
// with a rounded product (the loops in src/mc multiply only by powers of two before adding,
// which is exact either way). Calls of mc::vmath (libmvec) differ between clones by design.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RULETA_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define RULETA_VECTOR_CLONES
#endif
