// OMP_DYNAMIC=true lets the OpenMP runtime give any parallel region fewer
// threads than its num_threads clause asks (OpenMP 5.2 §2.6.1: with dyn-var
// true, 1 ≤ team size ≤ requested). The results must be the bits of one
// thread whatever team sizes the runtime picks; the one place where a
// region reuses another's split (NeighborList::build: the slots are filled
// from the search's per-range buffers) carries the number of ranges over,
// not the team size.
//
// The runtime's choice is made deterministic here: this executable defines
// GOMP_parallel (libgomp's entry for `#pragma omp parallel`), so the engine's
// regions come here first; while dyn-var is true some get one thread — what
// libgomp itself does (threads = cores − load average) when the load changes
// between two regions — and then it forwards to libgomp with its own
// adjustment off. Which ones: each region
// (its outlined function) is numbered in the order first seen, and its k-th
// run is shrunk when k + number is odd; so of two regions that always run
// one after the other (the two of NeighborList::build), exactly one is
// shrunk each time, alternately the first and the second.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>
#include <map>

#include "bed/bed_observables.hpp"
#include "bed/bed_protocol.hpp"
#include "engine/bed_engine.hpp"
#include "engine/cell_grid.hpp"
#include "engine/neighbor_list.hpp"

using namespace impactdem;
using namespace impactdem::bed;

namespace {
long g_regions = 0;  // regions seen by the interposer
long g_shrunk = 0;   // regions given one thread
std::map<void*, std::pair<long, long>> g_seen;  // outlined function → (number, runs so far)
}  // namespace

extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned num_threads, unsigned flags) {
  using Real = void (*)(void (*)(void*), void*, unsigned, unsigned);
  static const Real real = reinterpret_cast<Real>(::dlsym(RTLD_NEXT, "GOMP_parallel"));
  ++g_regions;
  if (!omp_get_dynamic() || num_threads == 1) return real(fn, data, num_threads, flags);
  auto [it, fresh] = g_seen.try_emplace(reinterpret_cast<void*>(fn), static_cast<long>(g_seen.size()), 0L);
  if ((it->second.first + it->second.second++) % 2 == 1) {
    num_threads = 1;
    ++g_shrunk;
  }
  // The choice is ours: libgomp's own (threads = cores − load average) is off for this region.
  omp_set_dynamic(0);
  real(fn, data, num_threads, flags);
  omp_set_dynamic(1);
}

namespace {

// The bed of unit_bed_determinism: 2500 grains, growth then settling, several list builds.
std::uint64_t run(int threads, std::int64_t* builds) {
  BedSettings b;
  b.count = 2500;
  b.size = Vec3(0.02, 0.02, 0.045);
  b.seed = 77;
  BedEngine e(random_bed(b), engine_config(b, ContactParams{}, Vec3(0, 0, -9.8), 5e-6, threads));
  for (const BedPhase& ph : bed_phases(b, 250, 250)) {
    enter_phase(e, ph, b);
    e.start_phase();
    e.advance(ph.end - ph.begin);
  }
  *builds = e.counters().builds;
  return state_hash(e.state(), e.list());
}

}  // namespace

TEST(OmpDynamic, EngineBitsDoNotDependOnTheTeamSizesTheRuntimeGives) {
  std::int64_t builds = 0;
  const std::uint64_t reference = run(1, &builds);
  ASSERT_GT(builds, 3) << "the run should cross several list builds";
  omp_set_dynamic(1);  // as OMP_DYNAMIC=true does
  g_regions = g_shrunk = 0;
  const std::uint64_t dynamic = run(3, &builds);
  omp_set_dynamic(0);
  if (g_regions == 0) GTEST_SKIP() << "not libgomp: the GOMP_parallel interposer saw no region";
  EXPECT_GT(g_shrunk, 0) << "no region got fewer threads: the test did not vary the team sizes";
  EXPECT_EQ(dynamic, reference) << g_shrunk << " of " << g_regions << " regions got one thread";
  std::printf("%ld of %ld parallel regions were given one thread\n", g_shrunk, g_regions);
}

// The list itself, built directly (four times, so that the per-range
// buffers of one build are there to be stale in the next, and each of the
// build's two regions is given one thread in some build): the same pairs in
// the same slots as a one-thread build.
TEST(OmpDynamic, NeighborListIsTheSameWhateverTheTeamSizes) {
  BedSettings b;
  b.count = 2500;
  b.size = Vec3(0.02, 0.02, 0.045);
  b.seed = 77;
  BedState s = random_bed(b);
  const EngineConfig c = engine_config(b, ContactParams{}, Vec3(0, 0, -9.8), 5e-6, 3);
  const double cutoff = 2.0 * c.max_radius + c.skin;
  for (Vec3& x : s.x) c.field.box.wrap(x);  // the list's precondition
  CellGrid g;
  g.build(s.x, c.field.box, cutoff);
  NeighborList one;
  one.build(s.x, s.id, g, c.field.box, cutoff, 1);
  ASSERT_GT(one.pairs(), 1000u);
  g_regions = g_shrunk = 0;
  NeighborList l;
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    omp_set_dynamic(1);  // as OMP_DYNAMIC=true does
    l.build(s.x, s.id, g, c.field.box, cutoff, 3);
    EXPECT_EQ(l.pairs(), one.pairs());
    EXPECT_EQ(l.offset, one.offset);
    EXPECT_TRUE(l.owner == one.owner);
    EXPECT_TRUE(l.partner == one.partner);
  }
  omp_set_dynamic(0);
  if (g_regions == 0) GTEST_SKIP() << "not libgomp: the GOMP_parallel interposer saw no region";
  // of the two regions of each build, one was given one thread
  EXPECT_GE(g_shrunk, 4) << "of " << g_regions << " regions";
}
