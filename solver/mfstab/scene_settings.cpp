#include "mfstab/scene_settings.hpp"

#include <limits>

namespace mfstab {

bool SceneOptions::given(const OptionName& o) const {
  return !o.toml.empty() && scene_.contains(std::string(o.toml));
}

std::string SceneOptions::spelling(const OptionName& o) const {
  return scene_.name() + ": " + std::string(o.toml);
}

std::string SceneOptions::text_or(const OptionName& o, const std::string& fallback) const {
  return scene_.text(std::string(o.toml), fallback);
}

double SceneOptions::number_or(const OptionName& o, double fallback) const {
  return scene_.number(std::string(o.toml), fallback);
}

long SceneOptions::integer_or(const OptionName& o, long fallback) const {
  return scene_.integer(std::string(o.toml), fallback, std::numeric_limits<long>::min(),
                        std::numeric_limits<long>::max());
}

bool SceneOptions::flag_or(const OptionName& o, bool fallback) const {
  return scene_.boolean(std::string(o.toml), fallback);
}

DiscretisationSpec read_discretisation(const Scene& s, int dim) {
  return read_discretisation(SceneOptions(s), dim);
}

Material read_material(const Scene& s) {
  return read_material(SceneOptions(s));
}

double bytes_per_particle(int dim) {
  return dim == 1 ? 800.0 : dim == 2 ? 2000.0 : 4000.0; // measured 1D 860, 2D 2250 (peak RSS)
}

nlohmann::json discretisation_json(const DiscretisationSpec& s) {
  auto key = [](const OptionName& o) { return std::string(o.json); };
  return {{key(option::spec_dim), s.dim},
          {key(option::kernel), to_string(s.kernel.frame)},
          {key(option::integration), to_string(s.integration)},
          {key(option::arrangement), to_string(s.arrangement)},
          {key(option::weight), to_string(s.kernel.weight)},
          {key(option::support), s.kernel.support_ratio},
          {key(option::gradient), to_string(s.kernel.gradient)},
          {key(option::eulerian_support), to_string(s.kernel.eulerian_support)},
          {key(option::stabilisation), s.kernel.stabilisation},
          {key(option::spacing), s.spacing},
          {key(option::density), s.density}};
}

RunSettings read_run(const Scene& s, const std::string& default_output) {
  constexpr long max_steps = 1000000000000L; // 1e12: a step count that still fits every counter
  RunSettings r;
  r.end_time = s.number("run.end_time", 0.0, 0.0, 1e9); // s
  r.periods = s.number("run.periods", 100.0, 1e-6, 1e9);
  r.dt = s.number("run.dt", 0.0, 0.0, 1e6); // s; 0: from the critical step
  r.dt_safety = s.number("run.dt_safety", 0.5);
  r.force_dt = s.boolean("run.force_dt", false);
  r.vtk = s.boolean("run.vtk", true);
  r.vtk_binary = scene_choice(s, "run.vtk_format", VtkFormat::binary) == VtkFormat::binary;
  r.adaptive_dt = s.boolean("run.adaptive_dt", false);
  r.output_every = s.integer("run.output_every", 50, 1, max_steps);
  r.checkpoint_every = s.integer("run.checkpoint_every", 5000, 1, max_steps);
  r.max_steps = s.integer("run.max_steps", 5000000, 1, max_steps);
  r.threads = s.integer("run.threads", 1, 1, 256);
  r.output = s.text("run.output", default_output);
  if (r.end_time < 0.0)
    throw InvalidInput("run.end_time = " + num(r.end_time) + " s: must be >= 0");
  if (!(r.periods > 0.0)) throw InvalidInput("run.periods = " + num(r.periods) + ": must be > 0");
  if (r.dt < 0.0)
    throw InvalidInput("run.dt = " + num(r.dt) + " s: must be >= 0 (0: from the critical step)");
  if (!(r.dt_safety > 0.0 && r.dt_safety <= 1.0))
    throw InvalidInput("run.dt_safety = " + num(r.dt_safety) + ": allowed (0, 1]");
  return r;
}

} // namespace mfstab
