#pragma once
// ParaView output: one VTK XML PolyData file (.vtp) per snapshot, particles
// in id order as vertices with position, radius, velocity, angular velocity
// and contact count (raw appended binary, little endian, Float64/Int32),
// and a .pvd collection that indexes the snapshots by simulated time.
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "engine/bed_state.hpp"

namespace impactdem::bed {

struct VtkEntry {
  std::int64_t step = 0;
  double time = 0.0;   // [s]
  std::string file;    // relative to the run directory
};

// The .vtp document of `s` (`contacts` by index), streamed to `out` in id
// order through a small buffer; to `path` atomically (temporary file +
// rename); or as a string (tests, small documents).
void write_vtp(std::ostream& out, const BedState& s, const std::vector<std::int32_t>& contacts, double time);
void write_vtp(const std::filesystem::path& path, const BedState& s, const std::vector<std::int32_t>& contacts,
               double time);
std::string vtp_document(const BedState& s, const std::vector<std::int32_t>& contacts, double time);
// The .pvd collection of `entries`.
std::string pvd_document(const std::vector<VtkEntry>& entries);

}  // namespace impactdem::bed
