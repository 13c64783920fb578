// The portable kernels (built with the project's flags) and the choice of
// kernel at run time.
#include <cstdlib>
#include <stdexcept>

#include "bed/pair_kernel_impl.hpp"

namespace impactdem::bed {

void pair_kernel_scalar(PairBatch& b, const ContactParams& p, double dt) { evaluate_batch<double>(b, p, dt); }
void pair_kernel_base(PairBatch& b, const ContactParams& p, double dt) {
  evaluate_batch<stdx::native_simd<double>>(b, p, dt);
}

std::vector<PairKernelInfo> available_pair_kernels() {
  std::vector<PairKernelInfo> k{{"scalar", pair_kernel_scalar, 1},
                                {"base", pair_kernel_base, static_cast<int>(stdx::native_simd<double>::size())}};
#if defined(IMPACTDEM_X86_KERNELS)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) k.push_back({"avx2", pair_kernel_avx2, 4});
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma")) k.push_back({"avx512", pair_kernel_avx512, 8});
#endif
  return k;
}

namespace {

PairKernelInfo find_kernel(const std::string& name) {
  for (const PairKernelInfo& k : available_pair_kernels())
    if (k.name == name) return k;
  throw std::runtime_error("pair kernel '" + name + "' is not available in this build or on this CPU");
}

PairKernelInfo choose_kernel() {
  if (const char* env = std::getenv("IMPACTDEM_PAIR_KERNEL"); env && *env) return find_kernel(env);
  return available_pair_kernels().back();
}

// Lanes past b.size, up to a whole vector, get a harmless pair (unit
// distance, zero radii: no contact), so a kernel may evaluate whole vectors.
void pad(PairBatch& b, int lanes) {
  const int end = (b.size + lanes - 1) / lanes * lanes;
  for (int c = b.size; c < end; ++c) {
    for (int d = 0; d < 3; ++d) {
      b.dx[d][c] = d == 0 ? 1.0 : 0.0;
      b.vi[d][c] = b.vj[d][c] = b.wi[d][c] = b.wj[d][c] = b.spring[d][c] = 0.0;
    }
    b.ri[c] = b.rj[c] = 0.0;
  }
}

PairKernelInfo& chosen_kernel() {
  static PairKernelInfo chosen = choose_kernel();
  return chosen;
}

}  // namespace

const PairKernelInfo& pair_kernel() { return chosen_kernel(); }
void use_pair_kernel(const std::string& name) { chosen_kernel() = find_kernel(name); }

void evaluate_pairs(PairBatch& b, const ContactParams& p, double dt) {
  const PairKernelInfo& k = pair_kernel();
  pad(b, k.lanes);
  k.run(b, p, dt);
}

void evaluate_pairs(const std::string& kernel, PairBatch& b, const ContactParams& p, double dt) {
  const PairKernelInfo k = find_kernel(kernel);
  pad(b, k.lanes);
  k.run(b, p, dt);
}

}  // namespace impactdem::bed
