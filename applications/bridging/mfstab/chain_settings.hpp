// The settings of the molecular chain's three models of the paper's example 4.2 (chain_coupling.hpp):
// which model, the LJ potential, the continuum's spacing, material and kernel, the bridging
// domain's overlap, weights and multipliers, the handshake's band and grading, and the initial
// wave. Lengths in units of the atom spacing r0 = 2^(1/6) sigma where the settings say so.
//
// Initial wave (Figure 7): u(X) = A gc(X - X_c) [1 + b cos(2 pi (X - X_c)/H)] for |X - X_c| <= L_c
// with the cut Gaussian gc(xi) = (exp(-(xi/s)^2) - exp(-(L_c/s)^2)) / (1 - exp(-(L_c/s)^2)); or a
// single-wavenumber packet u = A gc(xi) cos(k xi) (the reflection spectrum). Right-going: each
// part's velocity from the chain's dispersion, omega(k) = 2 sqrt(K/m) sin(k r0/2), group velocity
// c_g = r0 sqrt(K/m) cos(k r0/2), K = phi''(r0): v = env omega sin(k xi) - c_g env' cos(k xi)
// (v = -c u' for the Gaussian part); or at rest.
#pragma once

#include "mfstab/coupled_system.hpp"
#include "mfstab/enum_names.hpp"
#include "mfstab/internal_force.hpp"
#include "mfstab/lennard_jones.hpp"

#include <array>
#include <string>

namespace mfstab {

enum class ChainModelKind { full_md, bridging, handshake };
constexpr std::array<EnumName<ChainModelKind>, 3> names_of(ChainModelKind) {
  return {{{ChainModelKind::full_md, "full_md"},
           {ChainModelKind::bridging, "bridging"},
           {ChainModelKind::handshake, "handshake"}}};
}

enum class ConstraintFunctions { shepard, linear };
constexpr std::array<EnumName<ConstraintFunctions>, 2> names_of(ConstraintFunctions) {
  return {{{ConstraintFunctions::shepard, "shepard"}, {ConstraintFunctions::linear, "linear"}}};
}

struct ChainWave {
  double amplitude = 0.015; // A (sigma)
  double width = 50.0;      // s (r0)
  double cut = 150.0;       // L_c (r0)
  double modulation = 0.05; // b
  double wavelength = 6.25; // H (r0)
  double centre = 600.0;    // X_c (r0)
  double wavenumber = 0.0;  // k r0 of a single-wavenumber packet (0: the Figure 7 wave)
  bool right_going = true;  // else at rest
  /// Displacement and velocity at X (sigma) for a chain of spacing r0, stiffness K, mass m.
  void evaluate(double X, double r0, double K, double m, double& u, double& v) const;
};

struct ChainSettings {
  ChainModelKind kind = ChainModelKind::bridging;
  LennardJones potential;
  double atom_mass = 1.0;
  int full_atoms = 2001; // full_md
  int atoms = 1001;      // molecular domain of the coupled models
  int particles = 100;   // bridging continuum
  double spacing = 10.0; // continuum spacing h (r0)
  // bridging
  double overlap = 10.0;                            // width of [X_B, X_M] (h)
  std::array<double, 2> md_weight{1.0, 0.0};        // beta at X_B and X_M
  std::array<double, 2> continuum_weight{0.0, 1.0}; // beta^C at X_B and X_M
  double weight_floor = 1e-3;                       // of the mass weights
  CouplingOptions coupling;                         // multipliers, displacement correction
  ConstraintFunctions functions = ConstraintFunctions::linear;
  KernelSettings kernel;
  Integration integration = Integration::stress_points;
  Material material = CauchyBornChain{}; // the chain's own: psi = phi(F r0)/r0 (src cauchy_born)
  // handshake
  int band = 1;          // bonds in the handshake band
  bool graded = true;    // grade the elements from r0 to h, else jump to h at X_M
  double grading = 1.25; // ratio of successive element lengths
  ChainWave wave;
  bool fixed_ends = false; // hold the first atom and the last particle / node / atom at rest
  /// Throws InvalidInput naming the value: an overlap narrower than one continuum spacing, weights
  /// that are not a partition of unity, a wave reaching into the overlap, ...
  void validate() const;
};

/// The Cauchy-Born chain of this potential, psi = phi(F r0)/r0 with the atom spacing r0.
Material chain_cauchy_born_material(const LennardJones& lj);
/// The small-strain stand-in for the Cauchy-Born chain: neo-Hookean with lambda + 2 mu = K r0
/// (the chain's modulus per unit area in 1D), mu = lambda.
Material chain_small_strain_material(const LennardJones& lj);

} // namespace mfstab
