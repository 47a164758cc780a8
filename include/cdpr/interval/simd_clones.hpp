#pragma once
// CDPR_SIMD_CLONES before a function's definition compiles it twice on x86-64, for AVX2 and for
// the baseline (SSE2), and picks one when the program starts (GCC/Clang target_clones, an ifunc):
// one binary still runs on any x86-64 (the build does not use -march=native, performance.md).
// The clones give the same results bit for bit: the build forbids contraction into FMA
// (-ffp-contract=off, and "avx2" does not enable FMA) and any reassociation (-fno-fast-math), so
// each clone performs the same IEEE operations in the same order, wider vectors only where
// independent lanes allow; the rounding state (fp_state.hpp: MXCSR) governs both. GCC with glibc
// only: Clang does not clone function templates (Tape::forward) and has named the ifunc so that
// callers in other files miss it; musl has no ifunc. Elsewhere, or with -DCDPR_NO_SIMD_CLONES, it
// expands to nothing.
#include <climits>  // defines __GLIBC__ on glibc

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__GLIBC__) && !defined(CDPR_NO_SIMD_CLONES)
#define CDPR_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CDPR_SIMD_CLONES
#endif
