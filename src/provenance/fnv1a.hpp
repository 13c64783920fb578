#pragma once
// FNV-1a 64 (Fowler–Noll–Vo): the checksum of checkpoint payloads and scene
// hashes, and the state fingerprint of determinism tests.
//   h₀ = 0xcbf29ce484222325;  for each byte b: h = (h ⊕ b) · 0x100000001b3 (mod 2⁶⁴)
#include <cstddef>
#include <cstdint>

namespace impactdem {

// FNV-1a 64 over raw bytes, chained from `h`.
inline std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h = 0xcbf29ce484222325ULL) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) {
    h ^= p[k];
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace impactdem
