// The total-Lagrangian SPH schemes a user names with `--scheme` (beside the rate-form ones of
// ulsph_scheme.hpp), with the production code's own parameter names, shipped defaults and the
// source file of each formula, turned into mfstab's own discretisation (DiscretisationSpec: the
// Lagrangian kernel, nodal integration, corrected gradients, the pairwise hourglass penalty of
// pair_penalty.hpp) and material. The analysis and the solver then run that discretisation as any
// other: the stiffness by AD of the one internal force.
//
//   lammps-smd-tlsph  LAMMPS `pair smd/tlsph` (src/MACHDYN/pair_smd_tlsph.cpp): rho0, E, nu, hg,
//                     Q1, Q2, dx, h (LAMMPS's h, the support radius, m).
//   sphinxsys-tl      SPHinXsys total-Lagrangian solid (Integration1stHalfPK2 with the B-matrix
//                     correction): rho0, E, nu, dx, hdx, xi.
//
// A `--set NAME=VALUE` names a parameter in the code's own spelling; an unknown name, a value that
// is not a number or one outside its range is InvalidInput naming it and what is allowed.
#pragma once

#include "mfstab/discretisation.hpp"
#include "mfstab/material.hpp"
#include "mfstab/option_source.hpp"
#include "mfstab/ulsph_scheme.hpp"

#include <string>
#include <vector>

namespace mfstab {

struct TotalLagrangianParameter {
  SchemeParameter text; // name, default (as text), meaning, source
  double value;         // the default
  Interval allowed;
};

struct TotalLagrangianScheme {
  std::string name;    // "lammps-smd-tlsph"
  std::string summary; // one line
  std::vector<TotalLagrangianParameter> parameters;
  std::vector<std::string> formulas;    // "term: the code's file, function"
  std::vector<std::string> differences; // where mfstab's version differs from the code's
};

/// What a scheme's parameters make: the discretisation (validated) and the material.
struct TotalLagrangianSetting {
  DiscretisationSpec spec;
  Material material;
};

/// The total-Lagrangian schemes `--scheme` knows.
const std::vector<TotalLagrangianScheme>& total_lagrangian_schemes();
/// The scheme called `name`, or null.
const TotalLagrangianScheme* find_total_lagrangian_scheme(const std::string& name);
/// Every scheme name `--scheme` takes (rate-form and total-Lagrangian), "a | b | c".
std::string all_scheme_names();
/// InvalidInput naming `name` and every scheme allowed, unless it is one of them.
void require_known_scheme(const std::string& name);

/// The scheme's defaults with the assignments "NAME=VALUE" applied in order.
TotalLagrangianSetting total_lagrangian_setting(const TotalLagrangianScheme& scheme,
                                                const std::vector<std::string>& assignments);

/// The help text of a scheme: its parameters with defaults, its formulas' files, its differences.
std::string total_lagrangian_help(const TotalLagrangianScheme& scheme);

} // namespace mfstab
