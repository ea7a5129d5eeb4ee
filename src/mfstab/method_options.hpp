// The one reader of a method's options: the discretisation (DiscretisationSpec) and the material,
// from any OptionSource (scene file, command line, Python keywords, sidecar record). The keys in
// each source, the defaults (DiscretisationSpec{}, the paper's material) and the allowed ranges
// are written here once; the sidecar writers use the same record keys.
//
//   scene [discretisation]   command line     Python          sidecar record "discretisation"
//   kernel = "eulerian"      --kernel         kernel=         "kernel"
//   support = 2.5            --support        support=        "support_ratio"
//   spacing = 1e-3 (m)       --spacing        spacing=        "spacing_m"
//   [material] density       --density        density=        "density_kg_m3"
//   [material] mu (MPa)      --mu (MPa)       mu= (MPa)       record "material":
//                                                             "small_strain_shear_modulus_Pa"
//
//   const DiscretisationSpec spec = read_discretisation(source, 2);
//   const Material m = read_material(source);
#pragma once

#include "mfstab/discretisation.hpp"
#include "mfstab/material.hpp"
#include "mfstab/option_source.hpp"

namespace mfstab {

namespace option {
/// The spec's dimension in its sidecar record (each front end has its own dimension option).
inline constexpr OptionName spec_dim{"", "", "dim"};
inline constexpr OptionName kernel{"kernel", "discretisation.kernel", "kernel",
                                   "lagrangian (reference frame) | eulerian (current frame)"};
inline constexpr OptionName integration{"integration", "discretisation.integration", "integration",
                                        "nodal | stress-points"};
inline constexpr OptionName arrangement{
    "arrangement", "discretisation.arrangement", "arrangement",
    "centre (square lattice, cell-centre stress points) | triangles (finite-element mapping on a "
    "triangulated lattice) | tetrahedra (3D)"};
inline constexpr OptionName weight{"weight", "discretisation.weight", "weight",
                                   "quartic (eq. 4) | cubic | wendland-c2"};
inline constexpr OptionName support{"support", "discretisation.support", "support_ratio",
                                    "support ratio R0/h, in (1, 10]"};
inline constexpr OptionName gradient{
    "gradient", "discretisation.gradient", "gradient",
    "corrected | shepard (uncorrected Shepard) | sph (plain SPH sum, Lagrangian kernel)"};
inline constexpr OptionName eulerian_support{
    "eulerian_support", "discretisation.eulerian_support", "eulerian_support",
    "Eulerian support R0 in the current frame: fixed | scaled (by det F^(1/2))"};
inline constexpr OptionName stabilisation{
    "stabilisation",
    "discretisation.stabilisation",
    "stabilisation",
    "alpha of the non-affine stabilisation alpha G / R0^2 (Lagrangian kernel, corrected "
    "gradients; 0 = off), in [0, 10]",
    1.0,
    true};
inline constexpr OptionName spacing{"spacing", "discretisation.spacing", "spacing_m",
                                    "particle spacing h in m"};
inline constexpr OptionName density{"density", "material.density", "density_kg_m3",
                                    "reference density rho0 in kg/m^3"};
inline constexpr OptionName material{
    "material", "material.name", "name",
    "paper (eq. 10: c1 = 0.1256, c2 = 0.01012, lambda = 10.12 MPa) | neo-hookean | stvk | "
    "cauchy-born-lj (LJ triangular lattice, eq. 13-14, 19; reduced units, lengths in sigma, "
    "stresses in epsilon/sigma^2) | cauchy-born-lj-chain (1D)"};
inline constexpr OptionName mu{"mu", "material.mu", "small_strain_shear_modulus_Pa",
                               "shear modulus in MPa (neo-hookean, stvk)", 1e6};
inline constexpr OptionName lame_lambda{"lame_lambda", "material.lame_lambda",
                                        "small_strain_lame_lambda_Pa",
                                        "Lame lambda in MPa (neo-hookean, stvk)", 1e6};
} // namespace option

/// The allowed ranges (in the units the user writes).
namespace allowed {
inline const Interval support =
    Interval::left_open(1.0, 10.0, "R0 <= h leaves a particle without neighbours");
inline const Interval stabilisation =
    Interval::closed(0.0, 10.0, "0 = off; the non-affine stiffness alpha G / R0^2");
inline const Interval spacing = Interval::closed(1e-12, 1e3);    // m
inline const Interval density = Interval::closed(1e-6, 1e8);     // kg/m^3
inline const Interval mu = Interval::closed(1e-9, 1e9);          // MPa: 1 mPa to 1 PPa
inline const Interval lame_lambda = Interval::closed(-1e9, 1e9); // MPa
} // namespace allowed

/// The discretisation of dimension dim (validated): kernel, integration, arrangement, weight,
/// support, gradient, Eulerian support, stabilisation, spacing and density.
DiscretisationSpec read_discretisation(const OptionSource& s, int dim);
/// The reference density rho0 (kg/m^3) alone (mfstab exact).
double read_density(const OptionSource& s);
/// The material: name, and mu and lame_lambda (MPa; Pa in a sidecar) where the material takes
/// them.
Material read_material(const OptionSource& s);

} // namespace mfstab
