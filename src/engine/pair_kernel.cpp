// The portable kernels (built with the project's flags) and the choice of
// kernel at run time.
#include <cstdlib>
#include <stdexcept>

#include "engine/pair_kernel_impl.hpp"

namespace impactdem::bed {

double pair_kernel_scalar(const PairSlots& s, std::int64_t begin, std::int64_t end, const ContactParams& p,
                          double dt) {
  return evaluate_slot_range<double>(s, begin, end, p, dt);
}
double pair_kernel_base(const PairSlots& s, std::int64_t begin, std::int64_t end, const ContactParams& p, double dt) {
  return evaluate_slot_range<stdx::native_simd<double>>(s, begin, end, p, dt);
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

PairKernelInfo find_pair_kernel(const std::string& name) {
  for (const PairKernelInfo& k : available_pair_kernels())
    if (k.name == name) return k;
  throw std::runtime_error("pair kernel '" + name + "' is not available in this build or on this CPU (" +
                           pair_kernel_names() + ")");
}

std::string pair_kernel_names() {
  std::string names = "auto";
  for (const PairKernelInfo& k : available_pair_kernels()) names += ", " + k.name;
  return names;
}

PairKernelInfo resolve_pair_kernel(const std::string& choice) {
  if (choice != "auto") return find_pair_kernel(choice);
  if (const char* env = std::getenv("IMPACTDEM_PAIR_KERNEL"); env && *env) return find_pair_kernel(env);
  return available_pair_kernels().back();
}

double evaluate_slots(const std::string& kernel, const PairSlots& s, std::int64_t begin, std::int64_t end,
                      const ContactParams& p, double dt) {
  return find_pair_kernel(kernel).run(s, begin, end, p, dt);
}

}  // namespace impactdem::bed
