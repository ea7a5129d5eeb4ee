#include "mfstab/bar_scene.hpp"

#include "mfstab/input_checks.hpp"
#include "mfstab/time_step_choice.hpp"

#include <cmath>

namespace mfstab {

SceneSetup<1> setup_bar(const Scene& s, const RunSettings& rs, nlohmann::json& info) {
  const DiscretisationSpec spec = read_discretisation(s, 1);
  const Material mat = read_material(s);
  const long cells = s.integer("bar.cells", 400, 20, 2000000000L);
  const double v0 = s.number("pulse.velocity", 1e-3, -1e4, 1e4);
  const double width = s.number("pulse.width", 12.0, 1e-3, 1e9) * spec.spacing;
  const double centre = s.number("pulse.centre", 0.2);
  require_memory(double(cells) * bytes_per_particle(1), "bar.cells = " + std::to_string(cells));
  if (!(width > 0.0)) throw InvalidInput("pulse.width must be > 0");
  if (!(centre > 0.0 && centre < 1.0))
    throw InvalidInput("pulse.centre = " + num(centre) + ": allowed (0, 1) of the length");
  SceneSetup<1> st;
  InternalForce<1> force(make_chain(int(cells), spec.spacing, spec.integration, false), spec.kernel,
                         mat);
  st.system =
      std::make_unique<ParticleSystem<1>>(std::move(force), spec.density, Mat<1>::Identity());
  auto obs = std::make_unique<BarObserver>();
  const ParticleModel<1>& m = st.system->force().model();
  obs->length = cells * spec.spacing;
  obs->x_source = centre * obs->length;
  obs->width = width;
  for (const auto& X : m.X)
    obs->X.push_back(X(0));
  // small-strain uniaxial-strain wave speed c = sqrt(A_1111(I) / rho0)
  obs->continuum_speed = std::sqrt(tangent_moduli(mat, Mat3::Identity(), 1)(0, 0) / spec.density);
  st.initial.x = st.system->homogeneous_positions();
  st.initial.v.resize(st.initial.x.size());
  for (std::size_t I = 0; I < m.num_particles(); ++I) {
    const double z = (m.X[I](0) - obs->x_source) / width;
    st.initial.v(I) = v0 * std::exp(-z * z);
  }
  st.dt = choose_time_step<1>(*st.system, st.initial.x, spec.density, rs, 0.0, 0.0, info);
  st.end_time = rs.end_time > 0.0 ? rs.end_time : 0.6 * obs->length / obs->continuum_speed;
  info["bar"] = {{"cells", cells}, {"length_m", obs->length}};
  st.observer = std::move(obs);
  return st;
}

} // namespace mfstab
