#include "mfstab/bar_scene.hpp"

#include "mfstab/input_checks.hpp"
#include "mfstab/time_step_choice.hpp"

#include <cmath>

namespace mfstab {

BarSettings read_bar_settings(const Scene& s) {
  BarSettings b;
  b.spec = read_discretisation(s, 1);
  b.material = read_material(s);
  b.cells = s.integer("bar.cells", 400, 20, 2000000000L);
  b.velocity = s.number("pulse.velocity", 1e-3, -1e4, 1e4);
  b.width = s.number("pulse.width", 12.0, 1e-3, 1e9) * b.spec.spacing;
  b.centre = s.number("pulse.centre", 0.2);
  require_memory(double(b.cells) * bytes_per_particle(1), "bar.cells = " + std::to_string(b.cells));
  if (!(b.width > 0.0)) throw InvalidInput("pulse.width must be > 0");
  if (!(b.centre > 0.0 && b.centre < 1.0))
    throw InvalidInput("pulse.centre = " + num(b.centre) + ": allowed (0, 1) of the length");
  return b;
}

SceneSetup<1> build_bar(const BarSettings& b) {
  const DiscretisationSpec& spec = b.spec;
  SceneSetup<1> st;
  InternalForce<1> force(make_chain(int(b.cells), spec.spacing, spec.integration, false),
                         spec.kernel, b.material);
  st.system =
      std::make_unique<ParticleSystem<1>>(std::move(force), spec.density, Mat<1>::Identity());
  auto obs = std::make_unique<BarObserver>();
  const ParticleModel<1>& m = st.system->force().model();
  obs->length = b.cells * spec.spacing;
  obs->x_source = b.centre * obs->length;
  obs->width = b.width;
  for (const auto& X : m.X)
    obs->X.push_back(X(0));
  // small-strain uniaxial-strain wave speed c = sqrt(A_1111(I) / rho0)
  obs->continuum_speed =
      std::sqrt(tangent_moduli(b.material, Mat3::Identity(), 1)(0, 0) / spec.density);
  st.initial.x = st.system->homogeneous_positions();
  st.initial.v.resize(st.initial.x.size());
  for (std::size_t I = 0; I < m.num_particles(); ++I) {
    const double z = (m.X[I](0) - obs->x_source) / b.width;
    st.initial.v(I) = b.velocity * std::exp(-z * z);
  }
  st.observer = std::move(obs);
  return st;
}

SceneSetup<1> setup_bar(const BarSettings& b, const RunSettings& rs, nlohmann::json& info) {
  SceneSetup<1> st = build_bar(b);
  const auto& obs = static_cast<const BarObserver&>(*st.observer);
  st.dt = choose_time_step<1>(*st.system, st.initial.x, b.spec.density, rs, 0.0, 0.0, info);
  st.end_time = rs.end_time > 0.0 ? rs.end_time : 0.6 * obs.length / obs.continuum_speed;
  info["bar"] = {{"cells", b.cells}, {"length_m", obs.length}};
  return st;
}

} // namespace mfstab
