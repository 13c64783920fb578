// STREAM-like triad a = b + 3 c on arrays far larger than the cache (docs/performance.md, "Memory bandwidth").
// g++ -O3 -march=native -fopenmp scripts/triad.cpp -o triad && OMP_NUM_THREADS=2 ./triad [N=25e6 doubles per array] [REPEATS=10]
#include <omp.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
int main(int argc, char** argv) {
  const long n = argc > 1 ? atol(argv[1]) : 200000000L / 8;  // default 3 x 200 MB
  const int reps = argc > 2 ? atoi(argv[2]) : 10;
  std::vector<double> a(n), b(n), c(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) { a[i] = 0; b[i] = 1; c[i] = 2; }
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
    double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (t < best) best = t;
  }
  // 24 B per element counted (STREAM convention: 2 loads + 1 store, no write-allocate)
  std::printf("threads %d n %ld best %.4f s triad %.1f GB/s (check %g)\n", omp_get_max_threads(), n, best,
              24.0 * n / best / 1e9, a[n / 2]);
}
