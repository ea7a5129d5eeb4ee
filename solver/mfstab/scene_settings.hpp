// The sections every scene shares: [discretisation] and [material] (the same keys as `mfstab map`,
// read by the one reader of src/mfstab/method_options.hpp) and [run] (duration, time step, output
// and checkpoint intervals). Each reader validates what it reads and throws InvalidInput naming
// the file, the key, the value and the allowed range.
#pragma once

#include "mfstab/discretisation.hpp"
#include "mfstab/method_options.hpp"
#include "mfstab/scene.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace mfstab {

/// A scene file as an OptionSource: its keys are the options' toml names, its messages name the
/// file and the key ("scene.toml: discretisation.kernel"); what is read is recorded in the scene
/// (Scene::used) as by its own accessors.
class SceneOptions : public OptionSource {
public:
  explicit SceneOptions(const Scene& scene) : scene_(scene) {}
  bool offers(const OptionName& o) const override { return !o.toml.empty(); }
  bool given(const OptionName& o) const override;
  std::string spelling(const OptionName& o) const override;

protected:
  std::string text_or(const OptionName& o, const std::string& fallback) const override;
  double number_or(const OptionName& o, double fallback) const override;
  long integer_or(const OptionName& o, long fallback) const override;
  bool flag_or(const OptionName& o, bool fallback) const override;

private:
  const Scene& scene_;
};

/// An enum-valued key of a scene: parse_enum of its text, the message naming the file and key.
template <class E>
E scene_choice(const Scene& s, const std::string& key, E fallback) {
  return parse_enum<E>(s.text(key, to_string(fallback)), s.name() + ": " + key);
}

/// [discretisation] and material.density: dim from scene.dimension.
DiscretisationSpec read_discretisation(const Scene& s, int dim);

/// The discretisation as recorded in JSON outputs (summary, audit, point and map sidecars), under
/// the record keys of method_options.hpp: kernel, integration, arrangement, weight, support ratio,
/// gradient, Eulerian support, stabilisation, spacing (m) and density (kg/m^3).
nlohmann::json discretisation_json(const DiscretisationSpec& s);

/// [material]: name, mu and lame_lambda (MPa).
Material read_material(const Scene& s);

/// How VTK frames are written: run.vtk_format.
enum class VtkFormat { binary, ascii };
constexpr std::array<EnumName<VtkFormat>, 2> names_of(VtkFormat) {
  return {{{VtkFormat::binary, "binary"}, {VtkFormat::ascii, "ascii"}}};
}

/// [run]: how long, with which time step, what to write and how often.
struct RunSettings {
  double end_time = 0.0, periods = 100.0, dt = 0.0, dt_safety = 0.5;
  bool force_dt = false, vtk = true;
  /// run.vtk_format: "binary" (inline base64, exact, the default: several times faster to write
  /// and to read back) or "ascii" (12 significant digits, readable as text).
  bool vtk_binary = true;
  /// dt_n = dt * min(1, smallest principal stretch of F over the quadrature points): the critical
  /// step of a total-Lagrangian model shrinks with the current spacing (large compression).
  bool adaptive_dt = false;
  long output_every = 50, checkpoint_every = 5000, max_steps = 5000000, threads = 1;
  std::string output;
};

RunSettings read_run(const Scene& s, const std::string& default_output);

/// A lower estimate of the memory a particle of a scene takes (positions, velocities, masses,
/// neighbour lists, stress points, workspaces), in bytes: what the model-size budget multiplies
/// by the particle count before anything is allocated (measured: see the README's run section).
double bytes_per_particle(int dim);

} // namespace mfstab
