// A 1D chain of linear finite elements (uniaxial strain), the continuum of the handshake
// comparator (Broughton, Abraham, Bernstein & Kaxiras 1999: finite elements graded down to the
// lattice spacing where they meet the atoms). Element e between nodes e and e+1, length L_e:
//   F_e = (x_{e+1} - x_e) / L_e,   E = sum_e w_e L_e psi(F_e),   P_e = dpsi/dF (F_e),
//   f_e = -w_e P_e, f_{e+1} = +w_e P_e  (force per unit out-of-plane area),
//   M_J = sum_{e at J} w_e rho L_e / 2  (lumped; w_e the handshake weight of the element).
// psi and P from the same Material as the meshfree particles (first_piola of F = diag(F_e, 1, 1)),
// so that the comparator changes the coupling and the discretisation, not the material. With the
// Cauchy-Born chain material (psi = phi(F r0)/r0) an element of length r0 is exactly one bond.
//
// Units: those of the material and density (reduced LJ units in the chain scenes).
#pragma once

#include "mfstab/material.hpp"
#include "mfstab/second_order_system.hpp"

#include <vector>

namespace mfstab {

class FiniteElementChain : public SecondOrderSystem {
public:
  /// X: increasing node positions; weight: one per element (>= 0; a node needs mass > 0).
  FiniteElementChain(std::vector<double> X, std::vector<double> weight, Material material,
                     double density);

  /// Holds node J at rest.
  void fix(int J);

  int size() const override { return static_cast<int>(X_.size()); }
  void acceleration(double t, const Eigen::VectorXd& x, Eigen::VectorXd& a) override;
  void constrain_velocity(double, Eigen::VectorXd& v) override;

  const std::vector<double>& reference() const { return X_; }
  const Eigen::VectorXd& mass() const { return mass_; }
  /// Weighted stored energy of each element at positions x: w_e L_e (psi(F_e) - psi(1)).
  std::vector<double> element_energies(const Eigen::VectorXd& x) const;

private:
  std::vector<double> X_, weight_;
  Material material_;
  Eigen::VectorXd mass_;
  std::vector<char> fixed_;
};

} // namespace mfstab
