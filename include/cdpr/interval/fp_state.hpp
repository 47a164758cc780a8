#pragma once
// The floating-point state the interval core needs, set for the current thread and restored on
// scope exit. Set explicitly, whatever the caller left (a Python or MATLAB host, a library):
// - round to nearest: the widening rule's proof (rounding.hpp) assumes it;
// - DAZ off: with denormals-are-zero an input such as 1e-310 is read as 0, an error the
//   widening does not cover ([1e-310] * [1e300] would miss 1e-10);
// - FTZ on, for speed: the absolute term of the widening turns every exact zero into
//   +-2^-1022, and products of such bounds with numbers below 1 are subnormal, which x86
//   computes tens of times slower (Example 1's R1 system: one Krawczyk step 39 -> 8.6 us, one
//   interval Jacobian 7.2 -> 2.3 us, one HC4 pass 4.3 -> 2.3 us). Sound: a result below 2^-1022
//   in magnitude becomes +-0, an absolute error below 2^-1022, which the widening's absolute
//   term covers (rounding.hpp gives the argument for both cases);
// - every exception masked: inf - inf must give a NaN (mapped to an unbounded bound), not a trap.
// The sticky exception flags are kept. MXCSR and the x87 control word are per thread, so this is
// no global state. Elsewhere than x86 only the rounding mode is set (gradual underflow is the
// case the plain argument covers). Changing this state means changing rounding.hpp's proof and
// tests/interval's floating-point state tests with it.
#include <cfenv>

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define CDPR_HAVE_MXCSR 1
#endif

namespace cdpr::interval {

class ScopedFpState {
public:
    ScopedFpState() {
        std::fegetenv(&saved_env_);
#ifdef CDPR_HAVE_MXCSR
        saved_csr_ = _mm_getcsr();
#endif
        std::fesetround(FE_TONEAREST);  // x87 too: libm may use it
#ifdef CDPR_HAVE_MXCSR
        constexpr unsigned kFlags = 0x3f, kMaskAll = 0x1f80;  // RC = 00 (nearest), DAZ (0x40) = 0
        _mm_setcsr((saved_csr_ & kFlags) | kMaskAll | _MM_FLUSH_ZERO_ON);
#endif
    }
    ~ScopedFpState() {
        std::fesetenv(&saved_env_);
#ifdef CDPR_HAVE_MXCSR
        _mm_setcsr(saved_csr_);
#endif
    }
    ScopedFpState(const ScopedFpState&) = delete;
    ScopedFpState& operator=(const ScopedFpState&) = delete;

private:
    std::fenv_t saved_env_;
#ifdef CDPR_HAVE_MXCSR
    unsigned saved_csr_;
#endif
};

}  // namespace cdpr::interval
