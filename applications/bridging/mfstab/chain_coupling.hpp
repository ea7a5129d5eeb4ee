// The molecular chain of the paper's example 4.2 (Figures 7-8) as three models on one geometry:
//   full_md    the reference: a chain of `full_atoms` atoms, nearest-neighbour LJ (eq. 19);
//   bridging   `atoms` atoms and `particles` meshfree particles overlapping in a bridging domain
//              [X_B, X_M] (X_M the last atom, X_B = X_M - overlap h): Hamiltonian blended by the
//              weight beta (eq. 16), one constraint per atom in the overlap (eq. 17), multipliers
//              (eq. 18) and the velocity correction of coupled_system.hpp;
//   handshake  the comparator (Broughton et al. 1999): the same atoms, linear finite elements
//              from the last `band` bonds on, nodes on the atoms in the band [X_H, X_M], half
//              weights for the band's bonds and elements, the element size graded from r0 to h
//              (or straight to h).
// Lengths in units of the atom spacing r0 = 2^(1/6) sigma where the settings say so (positions of
// atom i: X = i r0); energies, masses and times in reduced LJ units (epsilon = sigma = m = 1).
//
// Bridging weights (linear ramps over the overlap, a partition of unity beta + beta^C = 1):
//   atom a:      mass max(beta(X_a), floor) m,  bond (a, a+1): (beta_a + beta_{a+1})/2;
//   particle J:  mass max(beta^C(X_J), floor) rho V_J;  quadrature point q: volume beta^C(X_q) V_q
// so the continuum's stored energy is sum_q beta^C V_q psi(F_q), through the unchanged internal
// force (eq. 8). rho = m / r0; the material is the Cauchy-Born chain, psi = phi(F r0)/r0 (or the
// neo-Hookean stand-in with the same small-strain modulus).
// Constraint functions: the Shepard functions of eq. 2 at the atom (`shepard`), or those
// corrected to reproduce linear fields, N_J = w_J (c0 + c1 (X_J - X)) with sum N_J = 1,
// sum N_J (X_J - X) = 0 (`linear`, reproducing-kernel correction; the default: without it a
// uniform strain violates eq. 17, since Shepard functions reproduce only constants).
//
#pragma once

#include "mfstab/atom_system.hpp"
#include "mfstab/chain_settings.hpp"
#include "mfstab/coupled_system.hpp"
#include "mfstab/fe_chain.hpp"
#include "mfstab/internal_force.hpp"
#include "mfstab/leapfrog.hpp"
#include "mfstab/particle_system.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace mfstab {

/// Energy of a state split by region (reduced energy units), relative to the chain at rest in its
/// reference configuration (the binding energy subtracted: e_a(X) for atoms, psi(I) for the
/// continuum).
struct ChainEnergies {
  double molecular = 0.0; // X < X_B
  double overlap = 0.0;   // X_B <= X <= X_M
  double continuum = 0.0; // X > X_M
  double total() const { return molecular + overlap + continuum; }
};

class ChainModel {
public:
  explicit ChainModel(ChainSettings settings);
  ChainModel(const ChainModel&) = delete;
  ChainModel& operator=(const ChainModel&) = delete;

  const ChainSettings& settings() const { return settings_; }
  SecondOrderSystem& system() { return *system_; }
  /// The initial wave (velocities as the wave gives them; Leapfrog::start applies eq. 17).
  LeapfrogState initial_state() const;
  /// Every atom and particle displaced by u = strain X (X from the chain's start), at rest.
  LeapfrogState uniform_strain_state(double strain) const;
  double r0() const { return r0_; }
  /// Region bounds X_B, X_M (sigma); the full MD chain uses those of the bridging geometry.
  double overlap_start() const { return X_B_; }
  double molecular_end() const { return X_M_; }
  /// Long-wave speed c = r0 sqrt(K/m) (sigma/tau) and K = phi''(r0).
  double wave_speed() const;
  double bond_stiffness() const;
  ChainEnergies energies(const Eigen::VectorXd& x, const Eigen::VectorXd& v) const;
  /// Atom positions X_a and displacements d_a.
  std::vector<std::array<double, 2>> atom_displacements(const Eigen::VectorXd& x) const;
  /// Continuum positions and displacement field there (meshfree: eq. 2 at the particles with the
  /// constraint functions; finite elements: the nodes), beyond X_M only.
  std::vector<std::array<double, 2>> continuum_displacements(const Eigen::VectorXd& x) const;
  /// max |g| of eq. 17 (0 for the full chain).
  double constraint_residual(const Eigen::VectorXd& x) const;
  int num_constraints() const;
  int num_unknowns() const { return system_->size(); }
  /// The shape-function row of eq. 17 at X (particle indices and N_J). Throws InvalidInput if
  /// no particle covers X.
  void shape_functions(double X, std::vector<int>& J, std::vector<double>& N) const;

private:
  ChainSettings settings_;
  double r0_ = 1.0, X_B_ = 0.0, X_M_ = 0.0;
  std::unique_ptr<AtomSystem<1>> atoms_;
  std::unique_ptr<ParticleSystem<1>> particles_;
  std::unique_ptr<FiniteElementChain> elements_;
  std::unique_ptr<CoupledSystem> coupled_;
  SecondOrderSystem* system_ = nullptr;
  int atom_offset_ = 0;                       // first atom unknown in the system's vector
  std::vector<double> atom_reference_energy_; // e_a at rest in X (the binding energy, subtracted)

  void build_full();
  void build_bridging();
  void build_handshake();
  std::vector<double> atom_weights() const; // beta at each atom (bridging)
};

} // namespace mfstab
