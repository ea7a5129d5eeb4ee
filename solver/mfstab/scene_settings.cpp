#include "mfstab/scene_settings.hpp"

namespace mfstab {

DiscretisationSpec read_discretisation(const Scene& s, int dim) {
  DiscretisationSpec d;
  d.dim = dim;
  d.kernel.frame = kernel_frame_from_string(s.text("discretisation.kernel", "lagrangian"));
  d.integration = integration_from_string(s.text("discretisation.integration", "stress-points"));
  d.arrangement = arrangement_from_string(s.text("discretisation.arrangement", "centre"));
  d.kernel.weight = weight_kind_from_string(s.text("discretisation.weight", "quartic"));
  d.kernel.support_ratio = s.number("discretisation.support", 2.0);
  d.kernel.gradient = gradient_kind_from_string(s.text("discretisation.gradient", "corrected"));
  d.kernel.eulerian_support =
      eulerian_support_from_string(s.text("discretisation.eulerian_support", "fixed"));
  d.kernel.stabilisation = s.number("discretisation.stabilisation", 0.0, 0.0, 10.0); // alpha, 0 off
  d.spacing = s.number("discretisation.spacing", 1e-3, 1e-12, 1e3);                  // m
  d.density = s.number("material.density", 1000.0, 1e-6, 1e8);                       // kg/m^3
  d.kernel.validate();
  if (!(d.spacing > 0.0 && d.spacing <= 1e3))
    throw InvalidInput("discretisation.spacing = " + num(d.spacing) + " m: allowed (0, 1000]");
  if (!(d.density > 0.0))
    throw InvalidInput("material.density = " + num(d.density) + " kg/m^3: must be > 0");
  return d;
}

Material read_material(const Scene& s) {
  // moduli in MPa, within 1e-9 to 1e9 MPa (1 mPa to 1 PPa) in size
  return make_material(s.text("material.name", "paper"),
                       s.number("material.mu", 1.0, 1e-9, 1e9) * 1e6,
                       s.number("material.lame_lambda", 1.0, -1e9, 1e9) * 1e6);
}

double bytes_per_particle(int dim) {
  return dim == 1 ? 800.0 : dim == 2 ? 2000.0 : 4000.0; // measured 1D 860, 2D 2250 (peak RSS)
}

nlohmann::json discretisation_json(const DiscretisationSpec& s) {
  return {{"dim", s.dim},
          {"kernel", to_string(s.kernel.frame)},
          {"integration", to_string(s.integration)},
          {"arrangement", to_string(s.arrangement)},
          {"weight", to_string(s.kernel.weight)},
          {"support_ratio", s.kernel.support_ratio},
          {"gradient", to_string(s.kernel.gradient)},
          {"eulerian_support", to_string(s.kernel.eulerian_support)},
          {"stabilisation", s.kernel.stabilisation},
          {"spacing_m", s.spacing},
          {"density_kg_m3", s.density}};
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
  const std::string format = s.text("run.vtk_format", "binary");
  if (format != "binary" && format != "ascii")
    throw InvalidInput("run.vtk_format = '" + format + "': allowed binary, ascii");
  r.vtk_binary = format == "binary";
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
