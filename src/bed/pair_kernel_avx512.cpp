// The pair kernel on 8 lanes; this file alone is built with -mavx512f
// (src/CMakeLists.txt) and runs only where the CPU has AVX-512F (pair_kernel.cpp).
#include "bed/pair_kernel_impl.hpp"

namespace impactdem::bed {

#if defined(IMPACTDEM_X86_KERNELS)
#if !defined(__AVX512F__)
#error "pair_kernel_avx512.cpp needs -mavx512f"
#endif
using Lanes8 = stdx::simd<double, stdx::simd_abi::deduce_t<double, 8>>;
void pair_kernel_avx512(PairBatch& b, const ContactParams& p, double dt) { evaluate_batch<Lanes8>(b, p, dt); }
#endif

}  // namespace impactdem::bed
