// The J2 constants of a scene's [material] section, in the scene's units: youngs_modulus (GPa),
// poisson_ratio, yield_stress (MPa), hardening_modulus (MPa); defaults copper (117 GPa, 0.35,
// 400 MPa, 100 MPa). Read by every scene kind with a J2 material (the Taylor bar, the plastic
// periodic patch).
#pragma once

#include "mfstab/j2_plasticity.hpp"
#include "mfstab/scene.hpp"

namespace mfstab {

/// The constants in SI (Pa), validated: InvalidInput "[material] ..." naming the value.
J2Plasticity read_j2_material(const Scene& s);

} // namespace mfstab
