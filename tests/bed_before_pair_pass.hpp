#pragma once
// A settling bed with contacts, mid-run, at the pair pass of a step: its step opened (kick and drift
// done, F = m g, τ = 0): what the pair pass of a step starts from. Shared by
// the tests of the fused pass (unit_fused_pass.cpp, unit_team_balance.cpp).
#include "bed/bed_protocol.hpp"
#include "engine/bed_engine.hpp"
#include "engine/verlet_step.hpp"

namespace impactdem::test {

using namespace impactdem::bed;

struct BedBeforePairPass {
  BedState state;
  NeighborList list;
  ForceField field;
  double dt = 5e-6;
};

inline BedBeforePairPass bed_before_pair_pass() {
  BedSettings b;
  b.count = 1500;
  b.radius = 1e-3;
  b.density = 200.0;
  b.size = Vec3(0.02, 0.02, 0.03);
  b.seed = 5;
  BedEngine e(random_bed(b), engine_config(b, ContactParams{}, Vec3(0, 0, -9.8), 5e-6, 2));
  for (const BedPhase& ph : bed_phases(b, 300, 300)) {
    enter_phase(e, ph, b);
    e.start_phase();
    e.advance(ph.end - ph.begin);
  }
  BedBeforePairPass bed{e.state(), e.list(), e.field(), e.config().dt};
  kick_and_drift(bed.state, bed.field, bed.dt, kRadiiUnchanged, 1);
  return bed;
}

}  // namespace impactdem::test
