// The pair kernel on 8 lanes; this file alone is built with -mavx512f
// (src/CMakeLists.txt) and runs only where the CPU has AVX-512F (pair_kernel.cpp).
#include "engine/pair_kernel_impl.hpp"

#if defined(IMPACTDEM_X86_KERNELS)
#include <immintrin.h>
#endif

namespace impactdem::bed {

#if defined(IMPACTDEM_X86_KERNELS)
#if !defined(__AVX512F__)
#error "pair_kernel_avx512.cpp needs -mavx512f"
#endif
using Lanes8 = stdx::simd<double, stdx::simd_abi::deduce_t<double, 8>>;

// The indexed loads as hardware gathers (vgatherdpd), and the row sign from
// one integer compare: the same values as the lane-by-lane generic SlotGather.
struct Gather8 {
  IMPACTDEM_LANES_INLINE static Lanes8 row_sign(const std::int32_t* i, const std::int32_t* j) {
    const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(i));
    const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(j));
    const __m256i gt = _mm256_cmpgt_epi32(a, b);                                  // −1 where i > j, else 0
    const __m256i s = _mm256_or_si256(_mm256_add_epi32(gt, gt), _mm256_set1_epi32(1));  // −1 or +1
    return Lanes8(_mm512_cvtepi32_pd(s));
  }
  IMPACTDEM_LANES_INLINE static Lanes8 one(const double* a, const std::int32_t* idx) {
    const __m256i i = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx));
    return Lanes8(_mm512_i32gather_pd(i, a, 8));
  }
  IMPACTDEM_LANES_INLINE static V3<Lanes8> three(const double* a, const std::int32_t* idx) {
    const __m256i i = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx));
    const __m256i i3 = _mm256_add_epi32(_mm256_add_epi32(i, i), i);  // 3 idx < 2³¹: beds below 7×10⁸ grains
    return {Lanes8(_mm512_i32gather_pd(i3, a, 8)), Lanes8(_mm512_i32gather_pd(i3, a + 1, 8)),
            Lanes8(_mm512_i32gather_pd(i3, a + 2, 8))};
  }
};

double pair_kernel_avx512(const PairSlots& s, std::int64_t begin, std::int64_t end, const ContactParams& p,
                          double dt) {
  return evaluate_slot_range<Lanes8, Gather8>(s, begin, end, p, dt);
}
#endif

}  // namespace impactdem::bed
