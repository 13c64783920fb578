// Throughput and latency of the AVX-512 operations the bed kernel is made
// of, on this machine (docs/performance.md, "Probes of the machine").
// Not part of the build; needs a CPU with AVX-512F:
//   g++ -O2 -march=native -ffp-contract=off scripts/probes/vector_units.cpp -o /tmp/vector_units && /tmp/vector_units
// Throughput: several independent chains, time per operation; latency:
// one chain. Data stay in L1.
#include <immintrin.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// 1/√x by a bit-level guess and four Newton steps (the division-free
// alternative to vsqrtpd + vdivpd: docs/performance.md, "Tried and not kept").
inline __m512d rsqrt_newton(__m512d x) {
  const __m512i guess = _mm512_sub_epi64(_mm512_set1_epi64(0x5fe6eb50c7b537a9LL), _mm512_srli_epi64(_mm512_castpd_si512(x), 1));
  __m512d y = _mm512_castsi512_pd(guess);
  const __m512d half_x = _mm512_mul_pd(_mm512_set1_pd(0.5), x), half = _mm512_set1_pd(0.5);
  for (int k = 0; k < 4; ++k)
    y = _mm512_add_pd(y, _mm512_mul_pd(y, _mm512_sub_pd(half, _mm512_mul_pd(half_x, _mm512_mul_pd(y, y)))));
  return y;
}

template <class Op>
__attribute__((noinline)) __m512d four_chains(Op op, long n) {
  __m512d a = _mm512_set1_pd(1.3), b = _mm512_set1_pd(1.7), c = _mm512_set1_pd(2.1), d = _mm512_set1_pd(0.9);
  for (long i = 0; i < n; ++i) {
    a = op(a);
    b = op(b);
    c = op(c);
    d = op(d);
  }
  return _mm512_add_pd(_mm512_add_pd(a, b), _mm512_add_pd(c, d));
}

template <class Op>
__attribute__((noinline)) __m512d one_chain(Op op, long n) {
  __m512d a = _mm512_set1_pd(1.3);
  for (long i = 0; i < n; ++i) a = op(a);
  return a;
}

template <class Op>
void report(const char* name, Op op, long n) {
  double t0 = now();
  volatile double sink = _mm512_reduce_add_pd(four_chains(op, n));
  const double through = (now() - t0) / (4.0 * n);
  t0 = now();
  sink = _mm512_reduce_add_pd(one_chain(op, n));
  const double latency = (now() - t0) / n;
  (void)sink;
  std::printf("%-28s throughput %6.3f ns   latency %6.3f ns\n", name, through * 1e9, latency * 1e9);
}

// Twelve independent products per iteration: the multiply ports' rate.
__attribute__((noinline)) double products(long n) {
  __m512d x[12];
  for (int k = 0; k < 12; ++k) x[k] = _mm512_set1_pd(1.0 + k);
  const __m512d m = _mm512_set1_pd(1.0000000001);
  for (long i = 0; i < n; ++i)
#pragma GCC unroll 12
    for (int k = 0; k < 12; ++k) x[k] = _mm512_mul_pd(x[k], m);
  __m512d s = x[0];
  for (int k = 1; k < 12; ++k) s = _mm512_add_pd(s, x[k]);
  return _mm512_reduce_add_pd(s);
}

// Four independent 8-index gathers per iteration from an L1-resident array
// of packed triplets.
__attribute__((noinline)) double gathers(const std::vector<double>& a, const std::vector<int>& idx, long n) {
  __m512d s0 = _mm512_setzero_pd(), s1 = s0, s2 = s0, s3 = s0;
  for (long r = 0; r < n; ++r) {
    const int* p = &idx[(r * 32) & 4064];
    const auto at = [&](int k) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 8 * k)); };
    s0 = _mm512_add_pd(s0, _mm512_i32gather_pd(at(0), a.data(), 8));
    s1 = _mm512_add_pd(s1, _mm512_i32gather_pd(at(1), a.data(), 8));
    s2 = _mm512_add_pd(s2, _mm512_i32gather_pd(at(2), a.data(), 8));
    s3 = _mm512_add_pd(s3, _mm512_i32gather_pd(at(3), a.data(), 8));
  }
  return _mm512_reduce_add_pd(_mm512_add_pd(_mm512_add_pd(s0, s1), _mm512_add_pd(s2, s3)));
}

// One chain of dependent scalar adds: its time per add is 2 cycles on a
// core whose fast adder has that latency (how the clock is estimated where
// the VM shows no cycle counter).
__attribute__((noinline)) double add_chain(long n) {
  double x = 1.0;
  const double y = 1e-9;
  for (long i = 0; i < n; ++i) asm volatile("vaddsd %1, %0, %0" : "+x"(x) : "x"(y));
  return x;
}

}  // namespace

int main() {
  {
    const long k = 400000000;
    const double t0 = now();
    volatile double x = add_chain(k);
    (void)x;
    const double per_add = (now() - t0) / k;
    std::printf("%-28s latency %6.3f ns (a clock of %.2f GHz if that is 2 cycles)\n", "vaddsd chain", per_add * 1e9,
                2.0 / per_add / 1e9);
  }
  const long n = 20000000;
  const __m512d one = _mm512_set1_pd(1.0000001);
  report("vsqrtpd (8 doubles)", [](__m512d x) { return _mm512_sqrt_pd(x); }, n);
  report("vdivpd (8 doubles)", [one](__m512d x) { return _mm512_div_pd(one, x); }, n);
  report("1/sqrt by Newton (8 doubles)", [](__m512d x) { return rsqrt_newton(x); }, n);

  const long m = 50000000;
  double t0 = now();
  volatile double sink = products(m);
  std::printf("%-28s throughput %6.3f ns\n", "vmulpd (8 doubles)", (now() - t0) / (12.0 * m) * 1e9);

  std::vector<double> a(3 * 2048, 1.0);
  std::vector<int> idx(4096);
  std::uint64_t state = 12345;
  for (int& i : idx) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    i = static_cast<int>((state >> 33) % 2048) * 3;
  }
  const long g = 2000000;
  t0 = now();
  sink = gathers(a, idx, g);
  std::printf("%-28s throughput %6.3f ns\n", "vgatherdpd (8 indices)", (now() - t0) / (4.0 * g) * 1e9);
  (void)sink;
}
