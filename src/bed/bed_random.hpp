#pragma once
// The project-defined random stream for bed scenes (docs/bed.md "Protocol": a seed means the
// same bed on every platform, so nothing here comes from <random>'s
// distributions, whose algorithms the standard leaves to the library).
//
//   seeding:  SplitMix64 (Steele, Lea & Flood 2014) expands the 64-bit seed
//             into the four 64-bit words of the generator state;
//   stream:   xoshiro256** 1.0 (Blackman & Vigna 2018);
//   uniform:  u = (next() >> 11) · 2⁻⁵³ ∈ [0, 1), exact in binary64.
//
// Grain k (k = 0, 1, …) takes three consecutive draws u_{3k}, u_{3k+1},
// u_{3k+2}: x = Lx·u_{3k}, y = Ly·u_{3k+1}, z = H·u_{3k+2} (docs/bed.md).
#include <cstdint>

namespace impactdem::bed {

// SplitMix64: one step of the seed expander.
inline std::uint64_t splitmix64(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class BedRandom {
 public:
  explicit BedRandom(std::uint64_t seed) {
    std::uint64_t s = seed;
    for (auto& w : s_) w = splitmix64(s);
  }

  // xoshiro256**: the next 64-bit word of the stream.
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // u = (next() >> 11) · 2⁻⁵³: the top 53 bits as a binary64 in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace impactdem::bed
