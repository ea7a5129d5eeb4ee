#include "mfstab/history_material.hpp"

namespace mfstab {

J2HistoryMaterial::J2HistoryMaterial(J2Plasticity m) : m_(m) {
  m_.validate();
}

Material J2HistoryMaterial::elastic_equivalent() const {
  return NeoHookean{m_.shear_modulus(), m_.lame_lambda()};
}

Mat3 J2HistoryMaterial::stress_update(const Mat3& F, const double* committed,
                                      double* updated) const {
  const J2Update u = j2_update(m_, F, J2State::load(committed));
  u.state.store(updated);
  return u.P;
}

double J2HistoryMaterial::elastic_energy(const Mat3& F, const double* h) const {
  return j2_elastic_energy(m_, F, J2State::load(h));
}

std::vector<std::pair<std::string, double>> J2HistoryMaterial::constants() const {
  return {{"j2_youngs_modulus_Pa", m_.youngs_modulus},
          {"j2_poisson_ratio", m_.poisson_ratio},
          {"j2_yield_stress_Pa", m_.yield_stress},
          {"j2_hardening_modulus_Pa", m_.hardening_modulus}};
}

double J2HistoryMaterial::plastic_work(const double* h) const {
  return j2_plastic_work(m_, h[6]);
}

} // namespace mfstab
