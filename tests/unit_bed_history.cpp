// Contact history in the bed engine: the tangential spring survives
// neighbour-list rebuilds and any reordering of the particles (it is keyed
// by ids), and the engine's force is the foundation's evaluator run through
// the project's Verlet scheme — one source of truth.
#include <gtest/gtest.h>

#include <map>

#include "engine/bed_engine.hpp"
#include "bed/bed_random.hpp"
#include "physics/contact_force.hpp"
#include "physics/contact_kinematics.hpp"

using namespace impactdem;
using namespace impactdem::bed;

namespace {

constexpr double R = 1e-3;
constexpr double kMass = 8.377580409572781e-07;  // (4/3)π R³ · 200 kg/m³

EngineConfig free_config(int threads = 1) {
  EngineConfig e;
  e.field.box = {0.02, 0.02, 0.02};
  e.field.floor_on = false;  // two grains alone in space
  e.field.gravity_on = false;
  e.dt = 5e-6;
  e.skin = 0.2e-3;
  e.max_radius = R;
  e.threads = threads;
  return e;
}

// Two grains overlapping along x, id 0 sliding along +y with spin: a
// sheared contact in zero gravity (it lasts a few steps).
BedState sheared_pair(bool swap_order) {
  BedState s;
  s.resize(2);
  const Vec3 xa(0.01, 0.01, 0.01), xb(0.01 + 2 * R - 2e-6, 0.01, 0.01);
  for (Index i = 0; i < 2; ++i) {
    const Index id = swap_order ? 1 - i : i;
    s.id[i] = id;
    s.x[i] = id == 0 ? xa : xb;
    s.v[i] = id == 0 ? Vec3(0.05, 0.02, 0.001) : Vec3(0.0, -0.01, 0.0);
    s.w[i] = id == 0 ? Vec3(0.0, 0.0, 3.0) : Vec3(1.0, 0.0, 0.0);
    s.radius[i] = R;
    s.mass[i] = kMass;
    s.inertia[i] = 0.4 * kMass * R * R;
  }
  s.x_ref = s.x;
  s.update_index_of_id();
  return s;
}

// A lasting sheared contact: id 1 rests on id 0, which rests on the floor
// (overlaps at the static loads mg/k_n, 2mg/k_n); id 1 slides along +y and
// spins, so the spring between them is loaded to the Coulomb cap.
BedState sheared_stack(bool swap_order) {
  BedState s;
  s.resize(2);
  const double g = 9.8, load = kMass * g / 1000.0;
  const Vec3 xa(0.01, 0.01, R - 2 * load), xb(0.01, 0.01, 3 * R - 3 * load);
  for (Index i = 0; i < 2; ++i) {
    const Index id = swap_order ? 1 - i : i;
    s.id[i] = id;
    s.x[i] = id == 0 ? xa : xb;
    s.v[i] = id == 0 ? Vec3::Zero() : Vec3(0.0, 0.02, 0.0);
    s.w[i] = id == 0 ? Vec3::Zero() : Vec3(0.5, 0.0, 2.0);
    s.radius[i] = R;
    s.mass[i] = kMass;
    s.inertia[i] = 0.4 * kMass * R * R;
  }
  s.x_ref = s.x;
  s.update_index_of_id();
  return s;
}

struct Trace {
  std::vector<Vec3> f0, t0, spring;
};

Trace run_pair(bool swap_order, int rebuild_every, int sort_every) {
  EngineConfig cfg = free_config();
  cfg.sort_every = sort_every;
  cfg.field.floor_on = true;
  cfg.field.gravity_on = true;
  BedEngine e(sheared_stack(swap_order), cfg);
  e.start_phase();
  Trace tr;
  for (int k = 0; k < 200; ++k) {
    if (rebuild_every > 0 && k % rebuild_every == 0) e.force_rebuild();
    e.advance(1);
    const BedState& s = e.state();
    const Index i0 = s.index_of_id[1];
    tr.f0.push_back(s.f[i0]);
    tr.t0.push_back(s.t[i0]);
    const ContactHistory h = e.history();
    tr.spring.push_back(h.size() ? h.spring[0] : Vec3::Zero());
  }
  return tr;
}

}  // namespace

TEST(BedHistory, ShearedPairSameForceWithAndWithoutForcedRebuilds) {
  const Trace plain = run_pair(false, 0, 1);
  const Trace rebuilt = run_pair(false, 1, 1);     // a rebuild (and sort) before every step
  const Trace reordered = run_pair(true, 3, 1);    // other index order, rebuilt every 3rd step
  const Trace unsorted = run_pair(true, 2, 0);     // never sorted
  ASSERT_GT(plain.spring[30].norm(), 0.0) << "the contact must be sheared";
  ASSERT_GT(plain.spring[199].norm(), 0.0) << "and stay in contact";
  for (std::size_t k = 0; k < plain.f0.size(); ++k) {
    SCOPED_TRACE(k);
    // bitwise: the same evaluator, the same orientation (by id), the same spring
    for (const Trace* t : {&rebuilt, &reordered, &unsorted}) {
      EXPECT_EQ(t->f0[k], plain.f0[k]);
      EXPECT_EQ(t->t0[k], plain.t0[k]);
      EXPECT_EQ(t->spring[k], plain.spring[k]);
    }
  }
}

TEST(BedHistory, EngineIsTheFoundationEvaluatorUnderVerlet) {
  // Hand-written two-particle Verlet with evaluate_contact (the project's
  // scheme, docs/bed.md) must give the engine's numbers bit for bit.
  const BedState s0 = sheared_pair(false);
  BedEngine e(s0, free_config());
  e.start_phase();
  const ContactParams p;
  const double dt = 5e-6;
  Vec3 x[2] = {s0.x[0], s0.x[1]}, v[2] = {s0.v[0], s0.v[1]}, w[2] = {s0.w[0], s0.w[1]}, f[2], t[2];
  Vec3 spring = Vec3::Zero();
  const double kv = 0.5 * dt / kMass, kw = 0.5 * dt / (0.4 * kMass * R * R);
  auto forces = [&](double h) {
    const ContactKinematics k = sphere_sphere_kinematics(x[0] - x[1], R, R, v[0], v[1], w[0], w[1]);
    f[0] = f[1] = t[0] = t[1] = Vec3::Zero();
    if (k.overlap > 0.0) {
      const ContactForce c = evaluate_contact(p, k, spring, h);
      f[0] += c.force_i;
      t[0] += c.torque_i;
      f[1] += -c.force_i;
      t[1] += c.torque_j;
    } else {
      spring.setZero();
    }
  };
  forces(0.0);
  for (int id = 0; id < 2; ++id) {
    ASSERT_EQ(e.state().f[e.state().index_of_id[id]], f[id]) << "initial force " << id;
    ASSERT_EQ(e.state().t[e.state().index_of_id[id]], t[id]) << "initial torque " << id;
  }
  for (int step = 0; step < 80; ++step) {
    for (int i = 0; i < 2; ++i) {
      v[i] += kv * f[i];
      w[i] += kw * t[i];
      x[i] += dt * v[i];
    }
    forces(dt);
    for (int i = 0; i < 2; ++i) {
      v[i] += kv * f[i];
      w[i] += kw * t[i];
    }
    e.advance(1);
    const BedState& s = e.state();
    for (int id = 0; id < 2; ++id) {
      const Index i = s.index_of_id[id];
      ASSERT_EQ(s.x[i], x[id]) << "step " << step;
      ASSERT_EQ(s.v[i], v[id]) << "step " << step;
      ASSERT_EQ(s.w[i], w[id]) << "step " << step;
      ASSERT_EQ(s.f[i], f[id]) << "step " << step;
    }
  }
}

TEST(BedHistory, SpringDeletedWhenContactEnds) {
  BedState s = sheared_pair(false);
  s.v[0] = Vec3(-0.05, 0.02, 0.0);  // pull apart after a few steps
  BedEngine e(s, free_config());
  e.start_phase();
  e.advance(2);
  EXPECT_EQ(e.history().size(), 1u);
  e.advance(200);
  EXPECT_EQ(e.history().size(), 0u);
  for (const auto& component : e.list().spring)
    for (double sp : component) EXPECT_EQ(sp, 0.0);
}

TEST(BedHistory, DenseBedHistoryUnchangedByRebuildAndSort) {
  // Many contacts: a rebuild with a spatial sort moves every slot, yet the
  // history by (owner id, partner id) is the same set of springs.
  BedState s;
  const int per = 8, n = per * per * per;
  const double a = 1.995e-3;  // lattice spacing just under 2R: every neighbour touches
  s.resize(n);
  BedRandom r(5);
  for (Index i = 0; i < n; ++i) {
    s.id[i] = (i * 7919) % n;  // a scrambled id order
    s.x[i] = Vec3((i % per) * a, ((i / per) % per) * a, (i / (per * per)) * a + R) +
             1e-6 * Vec3(r.uniform(), r.uniform(), r.uniform());
    s.v[i] = Vec3(r.uniform() - 0.5, r.uniform() - 0.5, r.uniform() - 0.5) * 0.05;
    s.radius[i] = R;
    s.mass[i] = kMass;
    s.inertia[i] = 0.4 * kMass * R * R;
  }
  s.x_ref = s.x;
  EngineConfig cfg = free_config(2);
  cfg.field.box = {per * a, per * a, 0.02};
  cfg.field.floor_on = true;
  cfg.sort_every = 1;
  BedEngine e(s, cfg);
  e.start_phase();
  e.advance(40);
  auto as_map = [](const ContactHistory& h) {
    std::map<std::pair<Index, Index>, Vec3, std::less<>> m;
    for (Index o = 0; o + 1 < static_cast<Index>(h.offset.size()); ++o)
      for (Index q = h.offset[o]; q < h.offset[o + 1]; ++q) m[{o, h.partner_id[q]}] = h.spring[q];
    return m;
  };
  const auto before = as_map(e.history());
  // Any reordering: a scrambled copy of the state, its list rebuilt from
  // x_ref in the new order, the history reattached by ids...
  BedState scrambled = e.state();
  std::vector<Index> order(n);
  for (Index k = 0; k < n; ++k) order[k] = (k * 389 + 11) % n;
  scrambled.permute(order, 2);
  BedEngine b(scrambled, cfg);
  b.resume(e.history(), e.counters());
  const auto reordered = as_map(b.history());
  // ... and a rebuild with a spatial sort on top.
  b.rebuild_now();
  const auto resorted = as_map(b.history());
  EXPECT_GT(before.size(), 500u);
  for (const auto* m : {&reordered, &resorted}) {
    ASSERT_EQ(before.size(), m->size());
    for (const auto& [key, spring] : before) {
      ASSERT_TRUE(m->count(key));
      EXPECT_EQ(m->at(key), spring);
    }
  }
}
