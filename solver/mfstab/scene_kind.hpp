// Scene kinds: what `mfstab run` does with a scene file, kind by kind, behind one interface.
//
// A SceneKind names a kind (scene.kind), the dimensions it takes and how its settings are read.
// Reading gives a PreparedScene: every key of the kind read and checked, nothing built yet, so
// that the scene's unknown keys are refused (Scene::reject_unused) before any work. A prepared
// scene describes itself (the dry run), builds and runs into an output folder, and returns a
// SceneResult: the typed result of its kind, which writes its part of summary.json and the lines
// a front end prints. run_scene (run.hpp) looks the kind up in a SceneKinds list and never
// branches on it.
//
// The lists: the solver's own kinds (periodic_patch, bar, plate: solver_scene_kinds.hpp), the
// applications' above it (taylor_bar, nanoplate, chain), all of them assembled by
// all_scene_kinds() (applications/mfstab/all_scene_kinds.hpp) for the CLI and Python.
#pragma once

#include "mfstab/internal_force.hpp"
#include "mfstab/particle_system.hpp"
#include "mfstab/run_options.hpp"
#include "mfstab/scene.hpp"
#include "mfstab/scene_settings.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mfstab {

/// A scene's discretisation, material and the deformation gradient (embedded in 3D) and reference
/// volume (m^dim) of every quadrature point at its initial state, without running it: what the
/// preflight audit analyses.
struct SceneStates {
  int dim = 2;
  DiscretisationSpec spec;
  Material material;
  std::vector<Mat3> F;
  std::vector<double> volume;
};

/// A 2D scene's body at the state whose modes `mfstab modes --scene` computes: a dynamic scene's
/// particle system at its unperturbed initial state (its prescribed unknowns held), or a force
/// alone at a given configuration (the loaded nanoplate).
struct SceneBody2D {
  std::unique_ptr<ParticleSystem<2>> system;
  std::unique_ptr<InternalForce<2>> force; // when there is no system
  Configuration<2> configuration;          // the state analysed (with the system: its own)
  std::vector<char> fixed;                 // per unknown, 1 held
  double density = 0.0;                    // kg/m^3 (or the kind's units)
  std::optional<KernelSettings> kernel;    // the kind's own kernel, when it has one
  std::optional<double> loaded_strain;     // a loaded scene's nominal strain
  std::string omega2_unit = "rad^2/s^2";
};

/// Where a run writes: its folder, made ready by prepare() (created; another run's files refused,
/// or removed with --overwrite) once the scene is built, and the fingerprint of the scene's values
/// that its checkpoints carry.
struct RunTarget {
  std::string dir, fingerprint;
  std::function<void()> prepare;
};

/// A scene of one kind, its settings read and checked.
class PreparedScene {
public:
  virtual ~PreparedScene() = default;
  /// The folder its run writes by default (run.output).
  virtual std::string output_dir() const = 0;
  /// The dry run: what building the scene tells (time step, model size), added to `info`.
  virtual void describe(nlohmann::json& info) = 0;
  /// Builds the scene, prepares the target's folder and runs into it; adds its set-up to `info`.
  virtual std::unique_ptr<SceneResult> run(const RunTarget& target, const RunOptions& options,
                                           nlohmann::json& info) = 0;
  /// The initial states of its quadrature points (SceneKind::preflight kinds).
  virtual SceneStates initial_states();
  /// Its body for the modes (SceneKind::modes kinds, 2D).
  virtual SceneBody2D modes_body();
};

struct SceneKind {
  std::string name;
  std::vector<int> dimensions; // allowed, ascending
  int default_dimension = 0;   // scene.dimension's default (0: the first allowed)
  std::string dimension_note;  // after the allowed dimensions in messages, e.g. " (a block)"
  /// Files its runs write beside summary.json and the run loop's (a trailing '*': a prefix).
  std::vector<std::string> files;
  bool preflight = false; // offers initial_states()
  bool modes = false;     // offers modes_body() in 2D
  /// Reads the kind's keys of a scene of dimension `dim`; run.* keys are read already (`run`).
  std::function<std::unique_ptr<PreparedScene>(Scene& scene, int dim, const RunSettings& run)> read;
};

class SceneKinds {
public:
  SceneKinds() = default;
  explicit SceneKinds(std::vector<SceneKind> kinds) : kinds_(std::move(kinds)) {}
  /// This list followed by `more`.
  SceneKinds operator+(const SceneKinds& more) const;
  const std::vector<SceneKind>& list() const { return kinds_; }
  /// The kind of that name, or nullptr.
  const SceneKind* find(const std::string& name) const;
  /// The kind of that name; throws InvalidInput "scene.kind = '...': allowed are ..." otherwise.
  const SceneKind& at(const std::string& name) const;
  /// scene.dimension, by default the kind's (2 for a kind not in the list), in 1 to 3.
  long dimension(const Scene& scene, const SceneKind* kind) const;
  /// Whether a file of a run folder belongs to a run of some kind of the list.
  bool is_run_file(const std::string& name) const;

private:
  std::vector<SceneKind> kinds_;
};

bool allows_dimension(const SceneKind& kind, long dim);
/// Throws InvalidInput "scene.dimension = 3 for bar: allowed 1" unless the kind takes dim.
void check_dimension(const SceneKind& kind, long dim);

/// "periodic_patch, bar, plate" (names joined by ", ") or "periodic_patch (1, 2), bar (1)"
/// (with their dimensions) of the kinds that `keep` keeps.
std::string kind_names(const SceneKinds& kinds, bool with_dimensions,
                       const std::function<bool(const SceneKind&)>& keep);

} // namespace mfstab
