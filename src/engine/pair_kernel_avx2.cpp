// The pair kernel on 4 lanes; this file alone is built with -mavx2
// (src/CMakeLists.txt) and runs only where the CPU has AVX2 (pair_kernel.cpp).
#include "engine/pair_kernel_impl.hpp"

namespace impactdem::bed {

#if defined(IMPACTDEM_X86_KERNELS)
#if !defined(__AVX2__)
#error "pair_kernel_avx2.cpp needs -mavx2"
#endif
using Lanes4 = stdx::simd<double, stdx::simd_abi::deduce_t<double, 4>>;
double pair_kernel_avx2(const PairSlots& s, std::int64_t begin, std::int64_t end, const ContactParams& p, double dt) {
  return evaluate_slot_range<Lanes4>(s, begin, end, p, dt);
}
#endif

}  // namespace impactdem::bed
