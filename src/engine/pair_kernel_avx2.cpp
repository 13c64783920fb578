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
  // The 4 records from the six component vectors: two 4×4 transposes,
  // [F_x F_y F_z 0] and [u_x u_y u_z 0], then aligned 32-byte stores.
  IMPACTDEM_LANES_INLINE static void store_results(const V3<Lanes4>& f, const V3<Lanes4>& u, SlotResult* r) {
    const auto transpose = [](__m256d x, __m256d y, __m256d z, __m256d out[4]) {
      const __m256d zero = _mm256_setzero_pd();
      const __m256d xy_even = _mm256_unpacklo_pd(x, y), xy_odd = _mm256_unpackhi_pd(x, y);  // lanes 0,2 / 1,3
      const __m256d z0_even = _mm256_unpacklo_pd(z, zero), z0_odd = _mm256_unpackhi_pd(z, zero);
      out[0] = _mm256_permute2f128_pd(xy_even, z0_even, 0x20);
      out[1] = _mm256_permute2f128_pd(xy_odd, z0_odd, 0x20);
      out[2] = _mm256_permute2f128_pd(xy_even, z0_even, 0x31);
      out[3] = _mm256_permute2f128_pd(xy_odd, z0_odd, 0x31);
    };
    __m256d fr[4], ur[4];
    transpose(static_cast<__m256d>(f.x), static_cast<__m256d>(f.y), static_cast<__m256d>(f.z), fr);
    transpose(static_cast<__m256d>(u.x), static_cast<__m256d>(u.y), static_cast<__m256d>(u.z), ur);
    for (int l = 0; l < 4; ++l) {
      _mm256_store_pd(r[l].force, fr[l]);
      _mm256_store_pd(r[l].moment, ur[l]);
    }
  }
};

PairKernel pair_kernel_avx2(ContactModel model) { return SlotRangeKernels<Lanes4, Gather4>::for_model(model); }
#endif

}  // namespace impactdem::bed
