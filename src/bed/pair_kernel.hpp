#pragma once
// The contact evaluator of the bed's pair pass on a batch of candidate pairs,
// W pairs per instruction. pair_forces.cpp gathers the candidates (structure
// of arrays, below), one kernel evaluates all of them, and pair_forces.cpp
// scatters the results in list order. The kernel is the foundation's
// evaluator (physics/contact_force.hpp) instantiated on a SIMD type — no
// second copy of the law — and gives bitwise the same results on every
// instruction set, lane by lane (physics/lanes.hpp), so the choice below
// never changes a trajectory.
//
// Kernels (pair_kernel_*.cpp):
//   scalar   T = double, one pair at a time (the reference)
//   base     native_simd<double> of the baseline build (SSE2 on x86-64: 2 lanes)
//   avx2     4 lanes, a translation unit built with -mavx2 (x86-64 only)
//   avx512   8 lanes, -mavx512f -mfma (x86-64 only; no FMA is emitted:
//            -ffp-contract=off)
// The widest the CPU supports is taken at the first call; the environment
// variable IMPACTDEM_PAIR_KERNEL (scalar, base, avx2, avx512) overrides it.
#include <string>
#include <vector>

#include "physics/contact_params.hpp"

namespace impactdem::bed {

// Candidate pairs (i, j), i the owner, by batch entry c (components [d][c]).
struct alignas(64) PairBatch {
  static constexpr int kCapacity = 64;  // a multiple of the widest lane count
  int size = 0;
  // in
  double dx[3][kCapacity];         // x_i − x_j (nearest images)
  double ri[kCapacity], rj[kCapacity];
  double vi[3][kCapacity], vj[3][kCapacity];
  double wi[3][kCapacity], wj[3][kCapacity];
  double spring[3][kCapacity];     // in: ξ_s (history); out: updated, 0 where not in contact
  // out
  double force[3][kCapacity];      // F_i (on j: −F_i)
  double torque_i[3][kCapacity];
  double torque_j[3][kCapacity];
  double contact[kCapacity];       // 1 if ξ_n > 0 (the outputs are valid), else 0
};

using PairKernel = void (*)(PairBatch& b, const ContactParams& p, double dt);

struct PairKernelInfo {
  std::string name;
  PairKernel run = nullptr;
  int lanes = 1;
};

// The kernels this build has and this CPU can run, narrowest first.
std::vector<PairKernelInfo> available_pair_kernels();
// The one the pair pass uses (chosen once; see above).
const PairKernelInfo& pair_kernel();
// From now on the pair pass uses the named kernel (tests, benchmarks; not
// while a pass runs); throws if it is not available.
void use_pair_kernel(const std::string& name);
// Evaluates b with the chosen kernel (pads b to a whole number of lanes).
void evaluate_pairs(PairBatch& b, const ContactParams& p, double dt);
// Runs one named kernel (pads too); throws if it is not available.
void evaluate_pairs(const std::string& kernel, PairBatch& b, const ContactParams& p, double dt);

// The instantiations, one per translation unit (pair_kernel_*.cpp).
void pair_kernel_scalar(PairBatch& b, const ContactParams& p, double dt);
void pair_kernel_base(PairBatch& b, const ContactParams& p, double dt);
#if defined(IMPACTDEM_X86_KERNELS)
void pair_kernel_avx2(PairBatch& b, const ContactParams& p, double dt);
void pair_kernel_avx512(PairBatch& b, const ContactParams& p, double dt);
#endif

}  // namespace impactdem::bed
