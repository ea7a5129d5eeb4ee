// The atomic nanoplate of the paper's section 4.2: a rectangular piece of the triangular lattice
// (one bond along x, rows along x), with a central crack made by removing the bonds across a
// horizontal line, the bottom row fixed and the top row displaced.
//
// Rows j = 0..ny-1 at y = j sqrt(3)/2 a, atoms i = 0..nx-1 at x = i a (+ a/2 in odd rows). The
// crack lies between rows jc = (ny-1)/2 and jc + 1; its faces are the groups
//   lower = {atoms of row jc with |x - xc| <= L/2},  upper = the same in row jc + 1,
// xc = the plate's centre, and every bond between a lower and an upper atom is removed (in LAMMPS:
// `neigh_modify exclude group lower upper`, the same set). Units: reduced LJ (lengths in sigma).
//
// Example:
//   AtomicPlate p = make_atomic_plate(270, 322, r0, 135.0 / 270.0 * 270 * r0);
//   std::vector<Bond<2>> b = plate_bonds(p, p.x, lj.cutoff);   // crack bonds removed
#pragma once

#include "mfstab/atoms.hpp"

#include <vector>

namespace mfstab {

enum class AtomGroup { interior, bottom, top, lower_face, upper_face };

struct AtomicPlate {
  int nx = 0, ny = 0;
  double spacing = 1.0;      // a (sigma)
  double crack_length = 0.0; // L (sigma); 0: no crack
  std::vector<Vec<2>> x;     // reference positions, index j * nx + i
  std::vector<AtomGroup> group;
  double width() const { return (nx - 1) * spacing + 0.5 * spacing; } // x extent of the atoms
  double height() const { return (ny - 1) * 0.5 * std::sqrt(3.0) * spacing; }
  double crack_y() const; // the crack line, midway between rows jc and jc + 1
};

/// Throws InvalidInput naming the value unless nx, ny >= 4, a > 0 and 0 <= L < the plate width
/// (a crack outside the plate).
AtomicPlate make_atomic_plate(int nx, int ny, double spacing, double crack_length);

/// Bonds of the plate in configuration y (positions, same order) shorter than `cutoff`, without the
/// bonds across the crack (lower face to upper face). Not periodic.
std::vector<Bond<2>> plate_bonds(const AtomicPlate& plate, const std::vector<Vec<2>>& y,
                                 double cutoff);

} // namespace mfstab
