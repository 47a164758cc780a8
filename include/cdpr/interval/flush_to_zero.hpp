#pragma once
// Flush-to-zero for the current thread, restored on scope exit.
//
// Why: the absolute term of the outward widening (rounding.hpp) turns every exact zero into
// +-2^-1022, and products of such bounds with numbers below 1 are subnormal, which x86 computes
// tens of times slower. Measured on Example 1's R1 system: one Krawczyk step 39 -> 8.6 us, one
// interval Jacobian 7.2 -> 2.3 us, one HC4 pass 4.3 -> 2.3 us with FTZ on.
// Why it stays sound: with FTZ (results only; inputs are not treated as zero, so no DAZ) a
// result whose magnitude is below 2^-1022 becomes +-0, an absolute error below 2^-1022, which the
// widening's absolute term 2^-1022 covers (rounding.hpp gives the argument for both cases).
// MXCSR is per thread, so this is no global state; elsewhere than x86 it does nothing, which is
// also sound (gradual underflow is the case the plain argument covers).
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define CDPR_HAVE_MXCSR 1
#endif

namespace cdpr::interval {

class ScopedFlushToZero {
public:
#ifdef CDPR_HAVE_MXCSR
    ScopedFlushToZero() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | _MM_FLUSH_ZERO_ON); }
    ~ScopedFlushToZero() { _mm_setcsr(saved_); }
#else
    ScopedFlushToZero() = default;
#endif
    ScopedFlushToZero(const ScopedFlushToZero&) = delete;
    ScopedFlushToZero& operator=(const ScopedFlushToZero&) = delete;

private:
#ifdef CDPR_HAVE_MXCSR
    unsigned saved_;
#endif
};

}  // namespace cdpr::interval
