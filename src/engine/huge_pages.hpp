#pragma once
// Transparent huge pages for the engine's big arrays. The pair pass gathers
// partners from arrays of tens of MB (the 207k bed: ≈ 140 MB in all); with
// 4 KiB pages every such gather needs one of ≈ 35,000 page translations and
// the TLB holds a few thousand, so most gathers also walk the page table.
// With 2 MiB pages the engine's arrays need ≈ 70 translations. Linux backs a
// range with huge pages when asked (madvise(MADV_HUGEPAGE), honoured where
// /sys/kernel/mm/transparent_hugepage/enabled is `madvise` or `always`)
// *before* its first touch, so new buffers are reserved, advised, then
// filled. Memory placement only: no result depends on it
// (docs/performance.md, "Huge pages").
#include <cstddef>
#include <vector>

namespace impactdem::bed {

// Advises the 2 MiB-aligned interior of [data, data + bytes); does nothing
// where the range holds no whole huge page or the system says no.
void advise_huge_pages(const void* data, std::size_t bytes);

// Capacity for at least n elements, a new buffer advised before its first
// touch (contents kept); `slack` extra elements are reserved with it.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n, std::size_t slack = 0) {
  if (v.capacity() >= n) return;
  std::vector<T> fresh;
  fresh.reserve(n + slack);
  advise_huge_pages(fresh.data(), fresh.capacity() * sizeof(T));
  fresh.insert(fresh.end(), v.begin(), v.end());
  v.swap(fresh);
}

// Moves v's contents into a new, advised buffer (arrays filled elsewhere,
// e.g. read from a checkpoint); small arrays are left alone.
template <class T>
void rehome_huge(std::vector<T>& v) {
  if (v.size() * sizeof(T) < (std::size_t{4} << 20)) return;
  std::vector<T> fresh;
  fresh.reserve(v.size());
  advise_huge_pages(fresh.data(), fresh.capacity() * sizeof(T));
  fresh.insert(fresh.end(), v.begin(), v.end());
  v.swap(fresh);
}

}  // namespace impactdem::bed
