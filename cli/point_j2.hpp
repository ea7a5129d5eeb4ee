// mfstab point with --material j2: a J2 plastic state (F and its committed history) analysed with
// the consistent tangent of the solver's return (plastic loading) and the elastic tangent at the
// same b^e (elastic unloading), each beside the material's acoustic-tensor verdict. The options
// of the state live here, in one place.
#pragma once

#include "command.hpp"
#include "options.hpp"

#include "mfstab/j2_point.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace mfstab::cli {

/// Text form of the J2 constants and history, as typed.
struct J2StateOptions {
  std::string constants = "117000,0.35,400,100"; // E (MPa), nu, sigma_y (MPa), H (MPa)
  double plastic_strain = 0.0;                   // eps_p of the committed history
  std::string plastic_metric;                    // C^p^-1, nine numbers row by row
  std::string elastic_strain;                    // b^e, nine numbers row by row
  J2Plasticity to_plasticity() const;
  /// The committed history at F (3D): from --plastic-metric or --elastic-left-cauchy-green
  /// (not both), or virgin (C^p^-1 = I); InvalidInput naming the value that does not fit.
  J2State to_history(const Mat3& F) const;
};
void add_j2_state_options(CLI::App& app, J2StateOptions& o);
/// InvalidInput naming the option when one of them is given without --material j2.
void refuse_j2_options_unless_j2(const CLI::App& app, const std::string& material);

/// Prints both verdicts and, with a non-empty output, writes their JSON record. Returns 0, or the
/// audit failure code when fail_on is set and either linearisation fails it.
int run_j2_point(const MethodOptions& method, const StateOptions& state, const J2StateOptions& j2,
                 int dimension, const std::string& fail_on, const std::string& output,
                 const Invocation& invocation);

} // namespace mfstab::cli
