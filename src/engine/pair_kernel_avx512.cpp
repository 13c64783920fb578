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
  // The 8 contact flags as bytes from a mask register (vpmovqb), not lane
  // by lane through the stack (the mask type has no public bit access: it
  // goes through a select and a compare).
  IMPACTDEM_LANES_INLINE static void store_flags(const Lanes8::mask_type& m, std::uint8_t* p) {
    const Lanes8 flag = select(m, Lanes8(1.0), Lanes8(0.0));
    const __mmask8 k = _mm512_cmpneq_pd_mask(static_cast<__m512d>(flag), _mm512_setzero_pd());
    _mm512_mask_cvtepi64_storeu_epi8(p, 0xFF, _mm512_maskz_set1_epi64(k, 1));
  }
  // The 8 records from the six component vectors: a transpose of the 8×8
  // block [F_x F_y F_z 0 u_x u_y u_z 0] in 24 shuffles, then one aligned
  // 64-byte store per slot (a whole cache line).
  IMPACTDEM_LANES_INLINE static void store_results(const V3<Lanes8>& f, const V3<Lanes8>& u, SlotResult* r) {
    const __m512d zero = _mm512_setzero_pd();
    const __m512d fx = static_cast<__m512d>(f.x), fy = static_cast<__m512d>(f.y), fz = static_cast<__m512d>(f.z);
    const __m512d ux = static_cast<__m512d>(u.x), uy = static_cast<__m512d>(u.y), uz = static_cast<__m512d>(u.z);
    // pairs (a_l, b_l) of lanes l = 2k (even) and 2k + 1 (odd) in 128-bit chunk k
    const __m512d fxy[2] = {_mm512_unpacklo_pd(fx, fy), _mm512_unpackhi_pd(fx, fy)};
    const __m512d fz0[2] = {_mm512_unpacklo_pd(fz, zero), _mm512_unpackhi_pd(fz, zero)};
    const __m512d uxy[2] = {_mm512_unpacklo_pd(ux, uy), _mm512_unpackhi_pd(ux, uy)};
    const __m512d uz0[2] = {_mm512_unpacklo_pd(uz, zero), _mm512_unpackhi_pd(uz, zero)};
    for (int odd = 0; odd < 2; ++odd) {
      // chunks 0, 1 (lanes 0–3) and 2, 3 (lanes 4–7) of the force and moment halves
      const __m512d f_lo = _mm512_shuffle_f64x2(fxy[odd], fz0[odd], _MM_SHUFFLE(1, 0, 1, 0));
      const __m512d f_hi = _mm512_shuffle_f64x2(fxy[odd], fz0[odd], _MM_SHUFFLE(3, 2, 3, 2));
      const __m512d u_lo = _mm512_shuffle_f64x2(uxy[odd], uz0[odd], _MM_SHUFFLE(1, 0, 1, 0));
      const __m512d u_hi = _mm512_shuffle_f64x2(uxy[odd], uz0[odd], _MM_SHUFFLE(3, 2, 3, 2));
      // record of chunk k: [fxy_k fz0_k uxy_k uz0_k]
      _mm512_store_pd(r[odd + 0].force, _mm512_shuffle_f64x2(f_lo, u_lo, _MM_SHUFFLE(2, 0, 2, 0)));
      _mm512_store_pd(r[odd + 2].force, _mm512_shuffle_f64x2(f_lo, u_lo, _MM_SHUFFLE(3, 1, 3, 1)));
      _mm512_store_pd(r[odd + 4].force, _mm512_shuffle_f64x2(f_hi, u_hi, _MM_SHUFFLE(2, 0, 2, 0)));
      _mm512_store_pd(r[odd + 6].force, _mm512_shuffle_f64x2(f_hi, u_hi, _MM_SHUFFLE(3, 1, 3, 1)));
    }
  }
};

PairKernel pair_kernel_avx512(ContactModel model) {
  return SlotRangeKernels<InterleavedPair<Lanes8>, InterleavedPairGather<Lanes8, Gather8>>::for_model(model);
}
#endif

}  // namespace impactdem::bed
