#pragma once
// The particles a thread works on inside a parallel region: the t-th of T
// contiguous, nearly equal ranges of [0, n). The engine's passes use this
// partition (and the pair pass the slots these particles own), so a thread
// keeps touching the same particles, slots and cache lines from pass to
// pass and step to step; a dynamic or differently chunked schedule moves
// every line between the cores' caches each pass and costs more than the
// whole second core gains (docs/performance.md, "Thread ranges"). The
// step's sweep, the fused pass, starts from it and moves its cut points
// slowly towards equal busy times (team_balance.hpp). The partition never
// changes a result: no particle's update depends on another's in these
// passes.
#include <omp.h>

#include <cstdint>

namespace impactdem::bed {

struct IndexRange {
  std::int32_t begin, end;
};

// The t-th of `team` ranges: [⌊n t/team⌋, ⌊n (t+1)/team⌋).
inline IndexRange thread_share(std::int32_t n, long t, long team) {
  return {static_cast<std::int32_t>(n * t / team), static_cast<std::int32_t>(n * (t + 1) / team)};
}

// This thread's range in the current team.
inline IndexRange thread_share(std::int32_t n) { return thread_share(n, omp_get_thread_num(), omp_get_num_threads()); }

}  // namespace impactdem::bed
