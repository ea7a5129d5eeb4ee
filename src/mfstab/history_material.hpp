// Materials with internal state at the quadrature points (history variables), as the internal
// force sees them: a stress update P = P(F, h_n) that also returns the updated history h_{n+1}.
//
// The internal force (internal_force.hpp) calls stress_update() at every quadrature point with the
// point's F and its committed history and writes the trial history; the owner of the history (the
// solver's ParticleSystem) commits the trial once per accepted step. Every evaluation between two
// commits starts from the same committed history, so a rejected or repeated evaluation (time-step
// estimate, a rollback, a resumed run) never changes the state.
//
// History sizes are fixed per material; the history of point q is h[q * history_size() ...].
// Energies per reference volume (J/m^3). Doubles only: the stability analysis, which differentiates
// the force, takes the materials of material.hpp; a J2 state is one of them with its history
// frozen (J2Point, j2_point.hpp: the same j2_update, generic in the scalar).
//
//   auto j2 = std::make_shared<J2HistoryMaterial>(J2Plasticity{117e9, 0.35, 400e6, 100e6});
//   InternalForce<3> force(model, settings, j2->elastic_equivalent(), j2);
#pragma once

#include "mfstab/j2_plasticity.hpp"
#include "mfstab/material.hpp"

#include <string>
#include <utility>
#include <vector>

namespace mfstab {

class HistoryMaterial {
public:
  virtual ~HistoryMaterial() = default;
  virtual std::string name() const = 0;
  /// Numbers of history per quadrature point.
  virtual int history_size() const = 0;
  /// The virgin state into h.
  virtual void initial_history(double* h) const = 0;
  /// First Piola-Kirchhoff stress (Pa) at F from the committed history; the updated history into
  /// `updated` (may not alias `committed`).
  virtual Mat3 stress_update(const Mat3& F, const double* committed, double* updated) const = 0;
  /// Recoverable (elastic) energy density at F with history h (J/m^3).
  virtual double elastic_energy(const Mat3& F, const double* h) const = 0;
  /// Plastic work density of history h (J/m^3).
  virtual double plastic_work(const double* h) const = 0;
  /// Equivalent plastic strain of history h.
  virtual double equivalent_plastic_strain(const double* h) const = 0;
  /// The plastic metric C^p^-1 of history h (dimensionless; I for a material without one).
  virtual Mat3 plastic_metric_inverse(const double* h) const = 0;
  /// The constants that define the material, by name with their units (for the frames' field
  /// data, from which the audit rebuilds the material).
  virtual std::vector<std::pair<std::string, double>> constants() const = 0;
};

/// J2 plasticity (j2_plasticity.hpp) as a history material: history C^p^-1 (6) and eps_p.
class J2HistoryMaterial : public HistoryMaterial {
public:
  /// Validates the constants (InvalidInput naming the value).
  explicit J2HistoryMaterial(J2Plasticity m);
  const J2Plasticity& parameters() const { return m_; }
  /// Neo-Hookean material with the same small-strain moduli: the elastic stiffness that the
  /// time-step estimate and wave speeds use.
  Material elastic_equivalent() const;

  std::string name() const override { return "j2-hencky"; }
  int history_size() const override { return J2State::size; }
  void initial_history(double* h) const override { J2State{}.store(h); }
  Mat3 stress_update(const Mat3& F, const double* committed, double* updated) const override;
  double elastic_energy(const Mat3& F, const double* h) const override;
  double plastic_work(const double* h) const override;
  double equivalent_plastic_strain(const double* h) const override { return h[6]; }
  Mat3 plastic_metric_inverse(const double* h) const override {
    return J2State::load(h).plastic_metric_inverse;
  }
  /// j2_youngs_modulus_Pa, j2_poisson_ratio, j2_yield_stress_Pa, j2_hardening_modulus_Pa.
  std::vector<std::pair<std::string, double>> constants() const override;

private:
  J2Plasticity m_;
};

} // namespace mfstab
