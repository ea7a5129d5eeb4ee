// Command-line options shared by the subcommands: the discretisation and the material.
#pragma once

#include "mfstab/dispersion.hpp"
#include "mfstab/stability.hpp"
#include "mfstab/stability_map.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace mfstab::cli {

/// Text form of the options, as typed; turned into library types (and validated) by the to_* calls.
struct DiscretisationOptions {
  std::string kernel = "lagrangian";
  std::string integration = "stress-points";
  std::string arrangement = "centre";
  std::string weight = "quartic";
  double support = 2.0;
  std::string gradient = "corrected";
  std::string eulerian_support = "fixed";
  double stabilisation = 0.0;
  double spacing = 1.0e-3;
  double density = 1000.0;
  DiscretisationSpec to_spec(int dim) const;
};

struct MaterialOptions {
  std::string name = "paper";
  double mu_mpa = 1.0;
  double lambda_mpa = 1.0;
  Material to_material() const;
};

struct AnalysisOptions {
  int k_samples = 16;
  double zero_tolerance = 1e-6;
  double imag_tolerance = 1e-6;
  bool no_refine = false;
  bool general_path = false;
  StabilityOptions to_options() const;
};

/// The grid of a map: --axes, --lambda1, --lambda2 (lo:hi:n; one value with lambda1:gamma
/// axes), --gamma, --rotation (degrees), --boundary-tolerance, --threads.
struct MapGridOptions {
  std::string lambda1 = "0.5:3:51", lambda2 = "0.5:3:51";
  std::string axes = "lambda1:lambda2", gamma = "-0.5:0.5:51";
  double rotation_deg = 0.0;
  double lambda3 = 1.0; // with --dimension 3
  double boundary_tolerance = 1e-3;
  int threads = 0;
  MapRequest to_request() const;
};

/// What every analysis of a discretisation takes: the discretisation, the material, the analysis.
struct MethodOptions {
  DiscretisationOptions disc;
  MaterialOptions material;
  AnalysisOptions analysis;
};

void add_method_options(CLI::App& app, MethodOptions& o);
void add_discretisation_options(CLI::App& app, DiscretisationOptions& o);
void add_map_grid_options(CLI::App& app, MapGridOptions& o);

/// One state's deformation gradient from --lambda1, --lambda2, --shear, --rotation (degrees), or
/// --F (four numbers F11,F12,F21,F22, which then replace the others).
struct StateOptions {
  double lambda1 = 1.0, lambda2 = 1.0, lambda3 = 1.0, shear = 0.0, rotation_deg = 0.0;
  std::string F;
  Mat<2> to_F() const;
  /// 3D: --F with nine numbers (row by row), or [[plane state, 0], [0, lambda3]].
  Mat<3> to_F3() const;
};
void add_state_options(CLI::App& app, StateOptions& o);
/// One finite number from text; InvalidInput "NAME = 'TEXT': expected one finite number".
double parse_number(const std::string& text, const std::string& name);
void add_material_options(CLI::App& app, MaterialOptions& o);
void add_analysis_options(CLI::App& app, AnalysisOptions& o);

nlohmann::json to_json(const DiscretisationSpec& s);
nlohmann::json to_json(const Material& m);
nlohmann::json to_json(const StabilityOptions& o);

/// The inverses, for reading a sidecar back (mfstab merge). Throw InvalidInput on a bad record.
DiscretisationSpec spec_from_json(const nlohmann::json& j);
Material material_from_json(const nlohmann::json& j);
StabilityOptions options_from_json(const nlohmann::json& j);

} // namespace mfstab::cli
