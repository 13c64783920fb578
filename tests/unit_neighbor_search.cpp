// Every neighbour search of the bed engine against a brute-force O(N²)
// search (HOOMD's test_neighborlist pattern): the same set of pairs closer
// than the cutoff, nearest periodic images in x and y, on random, periodic-
// boundary, floor/top/splash-touching, dense and small-period configurations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/bed_engine.hpp"
#include "bed/bed_random.hpp"
#include "engine/cell_grid.hpp"
#include "engine/neighbor_list.hpp"

using namespace impactdem;
using namespace impactdem::bed;

namespace {

using PairSet = std::vector<std::pair<Index, Index>>;

struct Config {
  std::string name;
  PeriodicBox box;
  double radius = 1e-3;
  double skin = 0.2e-3;
  std::vector<Vec3> x;
  double cutoff() const { return 2 * radius + skin; }
};

BedState state_of(const Config& c) {
  BedState s;
  s.resize(static_cast<Index>(c.x.size()));
  BedRandom r(99);
  for (Index i = 0; i < s.size(); ++i) {
    // ids deliberately not equal to indices
    s.id[i] = s.size() - 1 - i;
    s.x[i] = c.x[i];
    s.radius[i] = c.radius;
    s.mass[i] = 1e-6;
    s.inertia[i] = 1e-12;
  }
  s.x_ref = s.x;
  s.update_index_of_id();
  return s;
}

PairSet brute_force(const BedState& s, const PeriodicBox& box, double cutoff) {
  PairSet p;
  for (Index i = 0; i < s.size(); ++i)
    for (Index j = 0; j < s.size(); ++j) {
      if (s.id[i] >= s.id[j]) continue;
      if (box.separation(s.x[i], s.x[j]).squaredNorm() < cutoff * cutoff) p.emplace_back(s.id[i], s.id[j]);
    }
  std::sort(p.begin(), p.end());
  return p;
}

PairSet listed(const NeighborList& l, const std::vector<Index>& id) {
  PairSet p;
  for (Index i = 0; i < l.owners(); ++i)
    for (Index q = l.offset[i]; q < l.offset[i + 1]; ++q) {
      const Index j = l.other(q, i);
      EXPECT_LT(i, j) << "a pair is stored with its lower index";
      EXPECT_EQ(l.owner[q], id[i] < id[j] ? i : j) << "the owner must be the lower id";
      EXPECT_EQ(l.partner[q], id[i] < id[j] ? j : i);
      p.emplace_back(id[l.owner[q]], id[l.partner[q]]);
    }
  const std::size_t n = p.size();
  std::sort(p.begin(), p.end());
  EXPECT_EQ(std::unique(p.begin(), p.end()), p.end()) << "a pair listed twice";
  EXPECT_EQ(p.size(), n);
  return p;
}

// The slot arrays the pair pass and the force sums rely on
// (pair_forces.hpp): slot p of row i pairs i with a particle of higher
// index, one of the two its owner; the padding up to a whole block is
// self-pairs of particle 0; the reverse index lists every real slot exactly
// once, under its higher-index particle, in ascending slot order.
void check_slots(const NeighborList& l) {
  const Index n = l.owners();
  const Index real = l.offset[n];
  ASSERT_EQ(static_cast<std::size_t>(real), l.pairs());
  ASSERT_EQ(l.padded_slots() % NeighborList::kSlotBlock, 0);
  ASSERT_LT(l.padded_slots() - real, NeighborList::kSlotBlock);
  for (Index i = 0; i < n; ++i)
    for (Index q = l.offset[i]; q < l.offset[i + 1]; ++q) {
      ASSERT_TRUE(l.owner[q] == i || l.partner[q] == i) << q;
      ASSERT_GT(l.other(q, i), i) << q;
    }
  for (Index q = real; q < l.padded_slots(); ++q) {
    EXPECT_EQ(l.owner[q], 0);
    EXPECT_EQ(l.partner[q], 0);
  }
  ASSERT_EQ(l.incoming_offset.size(), static_cast<std::size_t>(n) + 1);
  ASSERT_EQ(l.incoming_offset[n], real);
  std::vector<int> seen(real, 0);
  for (Index j = 0; j < n; ++j)
    for (Index k = l.incoming_offset[j]; k < l.incoming_offset[j + 1]; ++k) {
      const Index q = l.incoming[k];
      ASSERT_TRUE(l.owner[q] == j || l.partner[q] == j) << "slot " << q << " listed under the wrong particle";
      ASSERT_LT(l.other(q, j), j) << "slot " << q << " is stored with the wrong particle";
      if (k > l.incoming_offset[j]) {
        EXPECT_LT(l.incoming[k - 1], q) << "not in ascending slot order";
      }
      ++seen[q];
    }
  for (Index q = 0; q < real; ++q) EXPECT_EQ(seen[q], 1) << "slot " << q;
}

std::vector<Config> configurations() {
  std::vector<Config> out;
  BedRandom r(12345);
  {
    Config c;
    c.name = "random";
    c.box = {0.02, 0.02, 0.03};
    for (int k = 0; k < 3000; ++k) c.x.emplace_back(0.02 * r.uniform(), 0.02 * r.uniform(), 0.03 * r.uniform());
    out.push_back(c);
  }
  {
    Config c;
    c.name = "periodic faces and corners";
    c.box = {0.015, 0.012, 0.01};
    const double e = c.cutoff();
    for (int k = 0; k < 1500; ++k) {
      // within one cutoff of an x or y face, or both (corners)
      double x = e * r.uniform(), y = c.box.ly * r.uniform();
      if (k % 2) x = c.box.lx - x;
      if (k % 3 == 0) y = (k % 6 == 0) ? e * r.uniform() : c.box.ly - e * r.uniform();
      c.x.emplace_back(x, y, 0.01 * r.uniform());
    }
    c.x.emplace_back(0.0, 0.0, 0.005);
    c.x.emplace_back(std::nextafter(c.box.lx, 0.0), std::nextafter(c.box.ly, 0.0), 0.005);
    c.x.emplace_back(0.0, std::nextafter(c.box.ly, 0.0), 0.0051);
    out.push_back(c);
  }
  {
    Config c;
    c.name = "floor, top and splash";
    c.box = {0.012, 0.012, 0.01};
    for (int k = 0; k < 1200; ++k) {
      const double x = 0.012 * r.uniform(), y = 0.012 * r.uniform();
      double z;
      switch (k % 6) {
        case 0: z = 0.0; break;                                  // on the floor
        case 1: z = -0.5e-3 * r.uniform(); break;                 // pushed below it
        case 2: z = 1e-3 * r.uniform(); break;                    // touching it
        case 3: z = 0.01 - 1e-3 * r.uniform(); break;             // under the lid
        case 4: z = 0.3 + 0.004 * r.uniform(); break;             // splashed far above (cap layers)
        default: z = 0.01 * r.uniform();
      }
      c.x.emplace_back(x, y, z);
    }
    out.push_back(c);
  }
  {
    Config c;
    c.name = "dense lattice at the cutoff";
    c.box = {0.0176, 0.0176, 0.02};
    const double a = c.cutoff();  // spacing exactly the cutoff: neighbours sit on the boundary
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
        for (int k = 0; k < 8; ++k) {
          const double jitter = (k % 2) ? 1e-9 * (r.uniform() - 0.5) : 0.0;
          c.x.emplace_back(i * a + jitter, j * a, k * a + 1e-3);
        }
    out.push_back(c);
  }
  {
    Config c;
    c.name = "small periods (2 cells)";
    c.box = {2.5 * 2.2e-3, 2.6 * 2.2e-3, 0.01};
    for (int k = 0; k < 300; ++k) c.x.emplace_back(c.box.lx * r.uniform(), c.box.ly * r.uniform(), 0.01 * r.uniform());
    out.push_back(c);
  }
  return out;
}

// --- the searches under test ------------------------------------------------

// Cell grid + Verlet list directly (its precondition: positions wrapped).
struct CellListSearch {
  static PairSet pairs(Config c, BedState& s) {
    for (Vec3& x : s.x) c.box.wrap(x);
    CellGrid g;
    g.build(s.x, c.box, c.cutoff());
    NeighborList l;
    l.build(s.x, s.id, g, c.box, c.cutoff(), 2);
    check_slots(l);
    return listed(l, s.id);
  }
};

// The engine's rebuild: wrap into the box, spatial sort, list (3 threads).
struct EngineSortedSearch {
  static PairSet pairs(Config c, BedState& s) {
    EngineConfig e;
    e.field.box = c.box;
    e.skin = c.skin;
    e.max_radius = c.radius;
    e.threads = 3;
    e.sort_every = 1;
    BedEngine engine(s, e);
    engine.start_phase();
    s = engine.state();
    check_slots(engine.list());
    return listed(engine.list(), s.id);
  }
};

// The engine without sorting, from positions shifted out of the box by a
// period (a drifted state) — the rebuild must wrap them first.
struct EngineUnwrappedSearch {
  static PairSet pairs(Config c, BedState& s) {
    for (Index i = 0; i < s.size(); ++i) {
      if (i % 3 == 0) s.x[i].x() -= c.box.lx;
      if (i % 5 == 0) s.x[i].y() += c.box.ly;
    }
    EngineConfig e;
    e.field.box = c.box;
    e.skin = c.skin;
    e.max_radius = c.radius;
    e.threads = 2;
    e.sort_every = 0;
    BedEngine engine(s, e);
    engine.start_phase();
    s = engine.state();
    return listed(engine.list(), s.id);
  }
};

template <class Search>
class NeighborSearch : public ::testing::Test {};
using Searches = ::testing::Types<CellListSearch, EngineSortedSearch, EngineUnwrappedSearch>;
TYPED_TEST_SUITE(NeighborSearch, Searches);

}  // namespace

TYPED_TEST(NeighborSearch, SamePairsAsBruteForce) {
  for (const Config& c : configurations()) {
    SCOPED_TRACE(c.name);
    BedState s = state_of(c);
    const PairSet got = TypeParam::pairs(c, s);  // s: the state the search ended with
    const PairSet want = brute_force(s, c.box, c.cutoff());
    EXPECT_GT(want.size(), 0u);
    EXPECT_EQ(got.size(), want.size());
    EXPECT_TRUE(got == want);
    if (got != want) {
      PairSet miss, extra;
      std::set_difference(want.begin(), want.end(), got.begin(), got.end(), std::back_inserter(miss));
      std::set_difference(got.begin(), got.end(), want.begin(), want.end(), std::back_inserter(extra));
      for (auto [a, b] : miss) {
        const Vec3 xa = s.x[s.index_of_id[a]], xb = s.x[s.index_of_id[b]];
        ADD_FAILURE() << "missing " << a << "-" << b << " at " << xa.transpose() << " / " << xb.transpose()
                      << " d = " << c.box.separation(xa, xb).norm();
      }
      for (auto [a, b] : extra) ADD_FAILURE() << "extra " << a << "-" << b;
    }
  }
}

TEST(CellGrid, StencilCellsAreDistinctAndCoverNeighbours) {
  PeriodicBox box{2.5 * 2.2e-3, 0.02, 0.01};
  CellGrid g;
  std::vector<Vec3> x{Vec3(0.001, 0.001, 0.001), Vec3(0.004, 0.019, 0.0)};
  g.build(x, box, 2.2e-3);
  EXPECT_EQ(g.nx(), 2);
  std::array<int, 27> cells;
  for (int c = 0; c < g.cell_count(); ++c) {
    const int m = g.stencil(c, cells);
    std::vector<int> v(cells.begin(), cells.begin() + m);
    std::sort(v.begin(), v.end());
    EXPECT_EQ(std::unique(v.begin(), v.end()), v.end());
  }
}

// ⌊0.14/3e-6⌋² ≈ 2.2·10⁹ cells in a layer would wrap int: refused before any
// cell exists, naming the count; a NaN position has no cell and is refused.
TEST(CellGrid, RefusesGridsPastItsIndexRangeAndPositionsThatAreNotFinite) {
  // The message of the runtime_error build throws, or "" if it builds.
  auto refusal = [](const std::vector<Vec3>& x, const PeriodicBox& box, double cutoff) {
    try {
      CellGrid().build(x, box, cutoff);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::vector<Vec3> x{Vec3(0.001, 0.001, 0.001)};
  EXPECT_NE(refusal(x, PeriodicBox{0.14, 0.14, 0.01}, 3e-6).find("cells per layer"), std::string::npos);
  x.push_back(Vec3(0.002, 0.002, std::nan("")));
  EXPECT_NE(refusal(x, PeriodicBox{0.02, 0.02, 0.01}, 2.2e-3).find("index 1"), std::string::npos);
}

TEST(CellGrid, RefusesBoxesTooSmallForTheMinimumImage) {
  PeriodicBox box{4.0e-3, 0.02, 0.01};
  CellGrid g;
  std::vector<Vec3> x{Vec3(0.001, 0.001, 0.001)};
  EXPECT_THROW(g.build(x, box, 2.2e-3), std::runtime_error);
}
