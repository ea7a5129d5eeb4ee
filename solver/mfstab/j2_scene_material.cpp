#include "mfstab/j2_scene_material.hpp"

#include <string>

namespace mfstab {

J2Plasticity read_j2_material(const Scene& s) {
  J2Plasticity m;
  m.youngs_modulus = s.number("material.youngs_modulus", 117.0) * 1e9;
  m.poisson_ratio = s.number("material.poisson_ratio", 0.35);
  m.yield_stress = s.number("material.yield_stress", 400.0) * 1e6;
  m.hardening_modulus = s.number("material.hardening_modulus", 100.0) * 1e6;
  try {
    m.validate();
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string("[material] ") + e.what());
  }
  return m;
}

} // namespace mfstab
