#pragma once
// A bed as a LAMMPS data file (atom_style sphere, units si), the input of
// the peer benchmark (/work/shared/bench): header with the atom count,
// "1 atom types", the box (periodic x and y over [0, L); z from the floor
// to well above the highest grain), then "Atoms # sphere" and one line per
// grain "id type diameter density x y z" (ids 1-based, in impactdem id
// order; positions wrapped into the box, printed with 17 significant digits
// so they read back bit for bit).
#include <string>

#include "engine/bed_state.hpp"
#include "engine/periodic_box.hpp"

namespace impactdem::bed {

// `density` [kg/m³] of every grain (LAMMPS derives the mass from it).
std::string lammps_data(const BedState& s, const PeriodicBox& box, double density, const std::string& title);

// z of the data file's upper box face: 1.25 × (highest grain top) + 10 R,
// room for grains that jump (a fixed LAMMPS boundary drops atoms beyond it).
double lammps_box_top(const BedState& s);

}  // namespace impactdem::bed
