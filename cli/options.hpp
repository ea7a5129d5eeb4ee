// Command-line options shared by the subcommands: the discretisation, the material, the analysis,
// a map's grid and one state, each read by its one reader (src/mfstab/method_options.hpp,
// analysis/mfstab/analysis_options.hpp) from the command line, and the sidecar records the
// subcommands write and read back (mfstab merge, report, compare).
#pragma once

#include "mfstab/analysis_options.hpp"
#include "mfstab/method_options.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>

namespace mfstab::cli {

/// The options of a reader on one subcommand's command line: registered from the reader itself
/// (each option it asks for, with its help and default: running it on OptionRecorder), read
/// back after parsing. The flag of key k is --k with '_' written '-'; messages name the flag.
class CommandLineOptions : public OptionSource {
public:
  CommandLineOptions() = default;
  CommandLineOptions(const CommandLineOptions&) = delete; // CLI11 holds the values' addresses
  CommandLineOptions& operator=(const CommandLineOptions&) = delete;

  /// Registers on app every option `reader` asks for, unless registered here already.
  void add(CLI::App& app, const std::function<void(const OptionSource&)>& reader);
  bool offers(const OptionName& o) const override { return !o.key.empty(); }
  bool given(const OptionName& o) const override;
  std::string spelling(const OptionName& o) const override;

protected:
  std::string text_or(const OptionName& o, const std::string& fallback) const override;
  double number_or(const OptionName& o, double fallback) const override;
  long integer_or(const OptionName& o, long fallback) const override;
  bool flag_or(const OptionName& o, bool fallback) const override;
  std::optional<std::vector<double>> numbers_or(const OptionName& o) const override;

private:
  struct Value {
    OptionUse::Type type = OptionUse::Type::text;
    CLI::Option* option = nullptr;
    std::string text;
    double number = 0.0;
    long integer = 0;
    bool flag = false;
  };
  std::map<std::string, Value, std::less<>> values_; // by key; nodes never move
  const Value* value(const OptionName& o) const;     // the given option's, else nullptr
};

/// --kernel ... --density (read_discretisation).
struct DiscretisationOptions : CommandLineOptions {
  DiscretisationSpec to_spec(int dim) const { return read_discretisation(*this, dim); }
};
/// --material, --mu, --lame-lambda (read_material).
struct MaterialOptions : CommandLineOptions {
  Material to_material() const { return read_material(*this); }
};
/// --k-samples ... --general-path (read_stability_options).
struct AnalysisOptions : CommandLineOptions {
  StabilityOptions to_options() const { return read_stability_options(*this); }
};
/// The grid of a map: --axes, --lambda1, --lambda2 (lo:hi:n; one value with lambda1:gamma
/// axes), --gamma, --rotation (degrees), --lambda3, --boundary-tolerance, --threads.
struct MapGridOptions : CommandLineOptions {
  int default_threads = 0; // set before add_map_grid_options
  MapRequest to_request() const { return read_map_grid(*this, default_threads); }
};
/// One state: --lambda1, --lambda2, --shear, --rotation (degrees), --lambda3, or --F.
struct StateOptions : CommandLineOptions {
  Mat<2> to_F() const { return read_state<2>(*this); }
  Mat<3> to_F3() const { return read_state<3>(*this); }
};
/// The options of one reader of a single value: add registers them, value() reads them.
template <auto reader>
struct ReaderOptions : CommandLineOptions {
  void add(CLI::App& app) {
    CommandLineOptions::add(app, [](const OptionSource& s) { reader(s); });
  }
  auto value() const { return reader(*this); }
};
using DimensionOption = ReaderOptions<&read_dimension>;       // --dimension: 2 or 3
using PathPointsOption = ReaderOptions<&read_points_per_leg>; // --points-per-leg
using DensityOption = ReaderOptions<&read_density>;           // --density (kg/m^3)
using BoundaryOption = ReaderOptions<&read_locate_boundary>;  // --no-boundary

/// What every analysis of a discretisation takes: the discretisation, the material, the analysis.
struct MethodOptions {
  DiscretisationOptions disc;
  MaterialOptions material;
  AnalysisOptions analysis;
};

void add_method_options(CLI::App& app, MethodOptions& o);
void add_discretisation_options(CLI::App& app, DiscretisationOptions& o);
void add_material_options(CLI::App& app, MaterialOptions& o);
void add_analysis_options(CLI::App& app, AnalysisOptions& o);
void add_map_grid_options(CLI::App& app, MapGridOptions& o);
void add_state_options(CLI::App& app, StateOptions& o);

/// A record of a sidecar ("discretisation", "material", "analysis" of a map's .csv.json) as an
/// OptionSource: the options' json keys, numbers in SI, every key present unless json_optional.
/// Messages name the record and key ("discretisation.kernel"); the caller adds the file.
class SidecarRecord : public OptionSource {
public:
  SidecarRecord(const nlohmann::json& record, std::string name);
  bool offers(const OptionName& o) const override { return !o.json.empty(); }
  bool given(const OptionName& o) const override;
  std::string spelling(const OptionName& o) const override;

protected:
  std::string text_or(const OptionName& o, const std::string& fallback) const override;
  double number_or(const OptionName& o, double fallback) const override;
  long integer_or(const OptionName& o, long fallback) const override;
  bool flag_or(const OptionName& o, bool fallback) const override;
  bool records_si() const override { return true; }

private:
  const nlohmann::json& record_;
  std::string name_;
  const nlohmann::json* find(const OptionName& o) const; // nullptr: absent and optional
  [[noreturn]] void wrong_type(const OptionName& o, const char* expected) const;
};

nlohmann::json to_json(const DiscretisationSpec& s);
nlohmann::json to_json(const Material& m);
nlohmann::json to_json(const StabilityOptions& o);

/// The inverses, for reading a sidecar back (mfstab merge). Throw InvalidInput on a bad record.
DiscretisationSpec spec_from_json(const nlohmann::json& j);
Material material_from_json(const nlohmann::json& j);
StabilityOptions options_from_json(const nlohmann::json& j);

} // namespace mfstab::cli
