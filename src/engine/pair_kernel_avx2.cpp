// The pair kernel on 4 lanes; this file alone is built with -mavx2
// (src/CMakeLists.txt) and runs only where the CPU has AVX2 (pair_kernel.cpp).
#include "engine/pair_kernel_impl.hpp"

#if defined(IMPACTDEM_X86_KERNELS)
#include <immintrin.h>
#endif

namespace impactdem::bed {

#if defined(IMPACTDEM_X86_KERNELS)
#if !defined(__AVX2__)
#error "pair_kernel_avx2.cpp needs -mavx2"
#endif
using Lanes4 = stdx::simd<double, stdx::simd_abi::deduce_t<double, 4>>;

// The generic loads, and the row sign from one integer compare (the same
// values as the generic lane-by-lane one).
struct Gather4 : SlotGather<Lanes4> {
  IMPACTDEM_LANES_INLINE static Lanes4 row_sign(const std::int32_t* i, const std::int32_t* j) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(i));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(j));
    const __m128i gt = _mm_cmpgt_epi32(a, b);                                // −1 where i > j, else 0
    const __m128i s = _mm_or_si128(_mm_add_epi32(gt, gt), _mm_set1_epi32(1));  // −1 or +1
    return Lanes4(_mm256_cvtepi32_pd(s));
  }
};

double pair_kernel_avx2(const PairSlots& s, std::int64_t begin, std::int64_t end, const ContactParams& p, double dt) {
  return evaluate_slot_range<Lanes4, Gather4>(s, begin, end, p, dt);
}
#endif

}  // namespace impactdem::bed
