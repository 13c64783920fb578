// The bed's pair kernels (bed/pair_kernel.hpp) evaluate the foundation's
// contact law on 1, 2, 4 or 8 lanes. On random contacts covering every
// branch of the law — stick and slip, loading and unloading, pairs that are
// just apart, springs that are zero or along the normal — each kernel gives
// bitwise the forces, torques and springs of the scalar one, and those equal
// the Eigen (few-body) evaluator's.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>

#include "bed/pair_kernel.hpp"
#include "physics/contact_force.hpp"

using namespace impactdem;
using namespace impactdem::bed;

namespace {

constexpr int kCap = PairBatch::kCapacity;

struct Coverage {
  int contacts = 0, apart = 0, stick = 0, slip = 0, loading = 0, unloading = 0;
};

// A batch of `n` random pairs of 1 mm grains (radii 0.8–1.2 mm).
PairBatch random_batch(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.8e-3, 1.2e-3), gap(-0.03, 0.005);
  PairBatch b;
  b.size = n;
  for (int c = 0; c < n; ++c) {
    b.ri[c] = r(rng);
    b.rj[c] = r(rng);
    Vec3 dir(u(rng), u(rng), u(rng));
    dir.normalize();
    // |x_ij| = (R_i + R_j)(1 + g): overlaps up to 3 %, some pairs just apart
    const double dist = (b.ri[c] + b.rj[c]) * (1.0 + gap(rng));
    const double scale = c % 11 == 0 ? 1e-4 : (c % 7 == 0 ? 1e-2 : 1.0);  // slow, fast, typical
    for (int d = 0; d < 3; ++d) {
      b.dx[d][c] = dist * dir[d];
      b.vi[d][c] = 0.1 * scale * u(rng);
      b.vj[d][c] = 0.1 * scale * u(rng);
      b.wi[d][c] = 100.0 * scale * u(rng);
      b.wj[d][c] = 100.0 * scale * u(rng);
    }
    // springs: zero (new contact), along n̂, small (stick) or long (slip)
    const double len = c % 5 == 0 ? 0.0 : 1e-6 * std::pow(10.0, 2.0 * u(rng));
    const Vec3 s = c % 13 == 1 ? Vec3(len * dir) : Vec3(len * Vec3(u(rng), u(rng), u(rng)).normalized());
    for (int d = 0; d < 3; ++d) b.spring[d][c] = s[d];
  }
  return b;
}

// The few-body evaluator on entry c (what a Verlet or projectile contact computes).
void check_against_eigen(const PairBatch& in, const PairBatch& out, int c, const ContactParams& p, double dt,
                         Coverage& cov) {
  const auto v = [&](const double (&a)[3][kCap]) { return Vec3(a[0][c], a[1][c], a[2][c]); };
  const ContactKinematics k = sphere_sphere_kinematics(v(in.dx), in.ri[c], in.rj[c], v(in.vi), v(in.vj),
                                                       v(in.wi), v(in.wj));
  if (k.overlap <= 0.0) {
    ++cov.apart;
    EXPECT_EQ(out.contact[c], 0.0);
    EXPECT_EQ(v(out.spring), Vec3::Zero());
    return;
  }
  ++cov.contacts;
  (k.overlap_rate > 0.0 ? cov.loading : cov.unloading)++;
  Vec3 spring = v(in.spring);
  const ContactForce f = evaluate_contact(p, k, spring, dt);
  (f.slipping ? cov.slip : cov.stick)++;
  EXPECT_EQ(out.contact[c], 1.0);
  const auto same = [](const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; };
  EXPECT_TRUE(same(v(out.force), f.force_i)) << c;
  EXPECT_TRUE(same(v(out.torque_i), f.torque_i)) << c;
  EXPECT_TRUE(same(v(out.torque_j), f.torque_j)) << c;
  EXPECT_TRUE(same(v(out.spring), spring)) << c;
}

// Bitwise equality of every output of entries [0, n).
void expect_same_outputs(const PairBatch& a, const PairBatch& b, int n, const std::string& what) {
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(std::memcmp(a.force[d], b.force[d], sizeof(double) * n), 0) << what;
    EXPECT_EQ(std::memcmp(a.torque_i[d], b.torque_i[d], sizeof(double) * n), 0) << what;
    EXPECT_EQ(std::memcmp(a.torque_j[d], b.torque_j[d], sizeof(double) * n), 0) << what;
    EXPECT_EQ(std::memcmp(a.spring[d], b.spring[d], sizeof(double) * n), 0) << what;
  }
  EXPECT_EQ(std::memcmp(a.contact, b.contact, sizeof(double) * n), 0) << what;
}

void compare_kernels(const ContactParams& p, Coverage& cov) {
  std::mt19937_64 rng(2024);
  const double dt = 5e-6;
  const auto kernels = available_pair_kernels();
  for (int round = 0; round < 200; ++round) {
    const int n = round % 3 == 0 ? kCap : 1 + static_cast<int>(rng() % kCap);  // partial batches too
    const PairBatch in = random_batch(rng, n);
    PairBatch reference = in;
    evaluate_pairs("scalar", reference, p, dt);
    for (int c = 0; c < n; ++c) check_against_eigen(in, reference, c, p, dt, cov);
    for (const PairKernelInfo& k : kernels) {
      PairBatch out = in;
      evaluate_pairs(k.name, out, p, dt);
      expect_same_outputs(reference, out, n, k.name);
    }
  }
}

}  // namespace

TEST(PairKernels, SimdLanesEqualScalarBitwise) {
  Coverage cov;
  compare_kernels(ContactParams{}, cov);
  // every branch of the law was exercised
  EXPECT_GT(cov.apart, 100);
  EXPECT_GT(cov.stick, 100);
  EXPECT_GT(cov.slip, 100);
  EXPECT_GT(cov.loading, 100);
  EXPECT_GT(cov.unloading, 100);
}

TEST(PairKernels, FrictionlessAndHighFriction) {
  for (double mu : {0.0, 0.9}) {
    ContactParams p;
    p.mu = mu;
    Coverage cov;
    compare_kernels(p, cov);
    EXPECT_GT(cov.contacts, 1000) << mu;
  }
}

TEST(PairKernels, ThePairPassTakesTheWidest) {
  const auto kernels = available_pair_kernels();
  ASSERT_GE(kernels.size(), 2u);
  EXPECT_EQ(kernels.front().name, "scalar");
  if (std::getenv("IMPACTDEM_PAIR_KERNEL")) GTEST_SKIP() << "kernel set by IMPACTDEM_PAIR_KERNEL";
  EXPECT_EQ(pair_kernel().name, kernels.back().name);
}
