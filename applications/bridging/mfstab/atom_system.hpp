// Atoms as a second system beside the particles, behind the same integrator interface
// (second_order_system.hpp): molecular dynamics with a pair potential,
//   m_a d_a'' = f_a = -dE/dx_a,   E = sum_bonds w_b phi(r_b)        (paper eq. 19, nearest
// neighbours by the potential's cutoff), forces from the one pair evaluator (src/mfstab/atoms.hpp).
// Masses are per atom (a weighted mass beta_a m_a in the bridging domain, eq. 16); atoms may be
// held fixed (velocity and acceleration zero). The bond list is fixed at construction (found in
// the reference configuration with the potential's cutoff, or given): atoms that move farther than
// the gap between the cutoff and the next shell would need a new list, which chains do not.
//
// Units: those of the potential and the masses (reduced LJ units in the chain scenes).
//
// Example:
//   AtomSystem<1> md(lj, X, find_bonds(X, box, lj.cutoff), std::vector<double>(X.size(), 1.0));
//   Leapfrog(0.01).advance(md, state);   // state.x: flat positions, dim per atom
#pragma once

#include "mfstab/atoms.hpp"
#include "mfstab/second_order_system.hpp"

#include <vector>

namespace mfstab {

template <int dim>
class AtomSystem : public SecondOrderSystem {
public:
  /// X: reference positions; mass: one per atom (> 0); box: the periodic cell (fixed).
  AtomSystem(LennardJones potential, std::vector<Vec<dim>> X, std::vector<Bond<dim>> bonds,
             std::vector<double> mass, PeriodicBox<dim> box = {});

  /// Holds these atoms at rest (all components).
  void fix(const std::vector<int>& atoms);

  int size() const override { return static_cast<int>(X_.size()) * dim; }
  /// a = f / m from pair_energy at positions x (flat, dim per atom); fixed atoms get 0.
  void acceleration(double t, const Eigen::VectorXd& x, Eigen::VectorXd& a) override;
  void constrain_velocity(double t, Eigen::VectorXd& v) override;

  const std::vector<Vec<dim>>& reference() const { return X_; }
  const std::vector<Bond<dim>>& bonds() const { return bonds_; }
  const LennardJones& potential() const { return potential_; }
  /// Mass per unknown (dim entries per atom).
  const Eigen::VectorXd& mass() const { return mass_; }
  /// Flat reference positions.
  Eigen::VectorXd reference_positions() const;
  /// Potential energy E and the outputs of the last acceleration() call.
  double potential_energy() const { return energy_; }
  const PairOutputs<dim>& outputs() const { return out_; }
  /// Energy of a state (positions x, velocities v): kinetic sum 1/2 m v^2 plus E(x).
  double energy(const Eigen::VectorXd& x, const Eigen::VectorXd& v) const;
  /// Per-atom energies 1/2 m_a |v_a|^2 + e_a at the state (x, v).
  std::vector<double> atom_energies(const Eigen::VectorXd& x, const Eigen::VectorXd& v) const;

private:
  LennardJones potential_;
  std::vector<Vec<dim>> X_;
  std::vector<Bond<dim>> bonds_;
  PeriodicBox<dim> box_;
  Eigen::VectorXd mass_;
  std::vector<char> fixed_;
  std::vector<Vec<dim>> pos_;
  PairOutputs<dim> out_;
  double energy_ = 0.0;

  void unpack(const Eigen::VectorXd& x, std::vector<Vec<dim>>& pos) const;
};

extern template class AtomSystem<1>;
extern template class AtomSystem<2>;
extern template class AtomSystem<3>;

} // namespace mfstab
