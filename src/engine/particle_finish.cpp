#include "engine/particle_finish.hpp"

namespace impactdem::bed {
namespace {

// The finishing loop on a record sum type (pair_forces.hpp's RecordSums or
// RecordSums8), compiled for the paper law or for the others (Paper).
template <class Sums, bool Paper>
inline __attribute__((always_inline)) void finish_loop(const ParticleForceSum& shared_sum, const KickDrift& shared_kd,
                                                       bool drift, const Index* which, Index from, Index to,
                                                       DriftExtremes& e_out) {
  // local copies: their pointers and the extremes stay in registers
  const ParticleForceSum sum = shared_sum;
  const KickDrift kd = shared_kd;
  DriftExtremes e = e_out;
  for (Index k = from; k < to; ++k) {
    const Index i = which ? which[k] : k;
    if (drift) {  // closing kick of this step, opening kick and drift of the next
      const ParticleForceSum::Totals total = sum.total_for<Sums, Paper>(i);
      kd.kick_kick_drift(i, total.force, total.torque, e);
    } else {  // closing kick only: F and τ stay
      sum.add_for<Sums, Paper>(i);
      kd.kick(i);
    }
  }
  e_out = e;
}

template <class Sums>
inline __attribute__((always_inline)) void finish_with(const ParticleForceSum& sum, const KickDrift& kd, bool drift,
                                                       const Index* which, Index from, Index to, DriftExtremes& e) {
  if (sum.is_paper()) finish_loop<Sums, true>(sum, kd, drift, which, from, to, e);
  else finish_loop<Sums, false>(sum, kd, drift, which, from, to, e);
}

void finish_baseline(const ParticleForceSum& sum, const KickDrift& kd, bool drift, const Index* which, Index from,
                     Index to, DriftExtremes& e) {
  finish_with<RecordSums>(sum, kd, drift, which, from, to, e);
}

#if defined(IMPACTDEM_X86_KERNELS)
// A record as one 512-bit vector: [F_x F_y F_z 0 u_x u_y u_z 0].
struct RecordSums8 {
  using Eight = double __attribute__((vector_size(64)));
  Eight sum = {};
  inline __attribute__((always_inline)) void add(const SlotResult& r) {
    sum += *static_cast<const Eight*>(__builtin_assume_aligned(static_cast<const void*>(&r), alignof(SlotResult)));
  }
  double force(int d) const { return sum[d]; }
  double moment(int d) const { return sum[4 + d]; }
};

__attribute__((target("avx512f"))) void finish_avx512(const ParticleForceSum& sum, const KickDrift& kd, bool drift,
                                                      const Index* which, Index from, Index to, DriftExtremes& e) {
  finish_with<RecordSums8>(sum, kd, drift, which, from, to, e);
}
#endif

}  // namespace

FinishParticles finish_particles_for_this_cpu() {
  static const FinishParticles chosen = [] {
#if defined(IMPACTDEM_X86_KERNELS)
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) return finish_avx512;
#endif
    return finish_baseline;
  }();
  return chosen;
}

}  // namespace impactdem::bed
