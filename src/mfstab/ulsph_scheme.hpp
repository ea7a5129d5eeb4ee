// The rate-form SPH schemes a user names with `--scheme`, with the production code's own parameter
// names, defaults and the source file of each formula, turned into UlsphSettings.
//
//   pysph-elastic   PySPH's ElasticSolidsScheme (Debian python3-pysph 1.0b1,
//                   pysph/sph/solid_mech/basic.py; tests/pysph/SCHEME.md reads every formula):
//                   E, nu, rho_ref, dx, hdx, kernel, artificial_stress_eps, n, alpha, beta,
//                   xsph_eps; and mfstab's deltap (dp / dx, where PySPH takes the value wdeltap).
//
// A `--set NAME=VALUE` assignment is read by assign_scheme_parameter: an unknown name, a value that
// is not a number (or, for kernel, not one of PySPH's class names) or a value outside the range
// (UlsphSettings::validate, after all assignments) is InvalidInput naming it and what is allowed.
#pragma once

#include "mfstab/ulsph_settings.hpp"

#include <string>
#include <vector>

namespace mfstab {

struct SchemeParameter {
  std::string name;          // the code's own name
  std::string default_value; // as the code (or its shipped example) has it
  std::string meaning;       // with the unit
  std::string source;        // the code's file that reads it, and where the default comes from
};

struct RateScheme {
  std::string name;    // "pysph-elastic"
  std::string summary; // one line
  std::vector<SchemeParameter> parameters;
  std::vector<std::string> formulas;    // "term: the code's file, function"
  std::vector<std::string> differences; // where mfstab's version differs from the code's
  UlsphSettings defaults;
};

/// The schemes `--scheme` knows.
const std::vector<RateScheme>& rate_schemes();
/// The scheme called `name`; InvalidInput naming it and the schemes allowed.
const RateScheme& rate_scheme(const std::string& name);

/// Applies "NAME=VALUE" to settings; InvalidInput for a malformed assignment, an unknown name (the
/// scheme's names listed) or a value that is not a number of the parameter's kind.
void assign_scheme_parameter(const RateScheme& scheme, const std::string& assignment,
                             UlsphSettings& settings);

/// The scheme's defaults with the assignments applied in order, then validated.
UlsphSettings scheme_settings(const RateScheme& scheme,
                              const std::vector<std::string>& assignments);

/// The help text of a scheme: its parameters with defaults, its formulas' files, its differences.
std::string scheme_help(const RateScheme& scheme);

} // namespace mfstab
