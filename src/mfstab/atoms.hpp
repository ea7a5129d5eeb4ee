// Atoms interacting by a pair potential: bonds, energy, forces and per-atom virials.
//
// The atomistic reference of the nanoscale examples (paper section 3, eq. 13-23) and the molecular
// part of the bridging-domain model (eq. 16-18) both use this one evaluator. An atom set is its
// positions x_i (length), an optional periodic box, and a list of bonds (pairs i < j with the
// periodic image of j); the energy is
//   E = sum_bonds phi(r_ij),  r_ij = |d_ij|,  d_ij = x_j + cell image_ij - x_i,
// counting only bonds with r_ij < cutoff. A bond list found with a skin (cutoff + skin) therefore
// gives the same energy as one rebuilt at every configuration, as long as no pair moves more than
// the skin; removing bonds from the list cuts the lattice (a crack, paper section 4.2).
//
// Per-atom quantities split each bond equally between its two atoms:
//   e_i = 1/2 sum_{bonds of i} phi(r),
//   W_i = 1/2 sum_{bonds of i} phi'(r)/r d (x) d      (energy; positive in tension),
// so sum_i W_i / V is the virial (Cauchy) stress of a static lattice, eq. (22)-(23), and W_i / V_i
// that of one atom with volume V_i.
//
// Example:
//   std::vector<Bond<2>> bonds = find_bonds(x, box, lj.cutoff);
//   PairOutputs<2> out;
//   double E = pair_energy(lj, bonds, x, box.cell, &out);   // out.force[i] = -dE/dx_i
#pragma once

#include "mfstab/lennard_jones.hpp"
#include "mfstab/particle_model.hpp"

#include <vector>

namespace mfstab {

template <int dim>
struct Bond {
  int i = 0, j = 0;                  // i < j
  Eigen::Matrix<int, dim, 1> image = // periodic image of j: d = x_j + cell image - x_i
      Eigen::Matrix<int, dim, 1>::Zero();
};

/// Every pair i < j (with its minimal periodic image) closer than `cutoff` in the configuration x.
template <int dim>
std::vector<Bond<dim>> find_bonds(const std::vector<Vec<dim>>& x, const PeriodicBox<dim>& box,
                                  double cutoff);

/// What pair_energy fills in when asked (each vector sized to the number of atoms).
template <int dim>
struct PairOutputs {
  std::vector<Vec<dim>> force;       // -dE/dx_i (energy / length)
  std::vector<double> atom_energy;   // e_i (energy)
  std::vector<Mat<dim>> atom_virial; // W_i (energy)
};

/// E = sum over bonds with r < potential.cutoff of phi(r) (energy). `cell` is the current periodic
/// cell (columns: lattice vectors), used for bonds across the box. With `out`, also the forces,
/// per-atom energies and virials. Throws InvalidInput if two bonded atoms coincide.
template <int dim>
double pair_energy(const LennardJones& potential, const std::vector<Bond<dim>>& bonds,
                   const std::vector<Vec<dim>>& x, const Mat<dim>& cell,
                   PairOutputs<dim>* out = nullptr);

} // namespace mfstab
