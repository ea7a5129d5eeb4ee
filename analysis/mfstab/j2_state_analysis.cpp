#include "mfstab/j2_state_analysis.hpp"

#include "mfstab/dispersion.hpp"

namespace mfstab {

J2State given_j2_history(const Mat3& F, double eps_p, const std::optional<Mat3>& plastic_metric,
                         const std::optional<Mat3>& elastic_left_cauchy_green,
                         const std::string& metric_name, const std::string& elastic_name) {
  if (plastic_metric && elastic_left_cauchy_green)
    throw InvalidInput(metric_name + " and " + elastic_name +
                       " both given: allowed one (they are the same history, C^p^-1 = F^-1 b^e "
                       "F^-T)");
  if (elastic_left_cauchy_green)
    return j2_history_from_elastic(F, *elastic_left_cauchy_green, eps_p);
  J2State h;
  h.eps_p = eps_p;
  if (plastic_metric) h.plastic_metric_inverse = *plastic_metric;
  require_j2_history(F, h);
  return h;
}

template <int dim>
void require_history_carrying(const DiscretisationSpec& spec, const Material& material,
                              const Mat<dim>& F) {
  for (const CellPointState<dim>& p : cell_point_states<dim>(spec, material, F))
    if ((p.F - F).norm() > 1e-10 * F.norm())
      throw InvalidInput(
          "a J2 state on this scheme (" + to_string(spec.kernel.frame) + " kernel, " +
          to_string(spec.integration) + ", " + to_string(spec.kernel.gradient) +
          " gradients): its " + (p.stress_point ? "stress point" : "particle") +
          " at X/h = " + format_point(Vec<dim>(p.X / spec.spacing)) +
          " carries F_q != F (|F_q - F| = " + num((p.F - F).norm()) +
          "), so one history cannot be every point's; allowed: schemes whose points all carry F "
          "(--gradient corrected)");
}

template <int dim>
J2StateVerdicts<dim> analyse_j2_state(const DiscretisationSpec& spec, const J2Plasticity& m,
                                      const Mat<dim>& F, const J2State& h,
                                      const StabilityOptions& options) {
  m.validate();
  const J2PointPair pair = j2_point_pair(m, embed_in_3d<dim, double>(F), h);
  require_history_carrying<dim>(spec, pair.unloading, F);
  return analyse_j2_state<dim>(StateAnalyser<dim>(spec, pair.unloading, options), m, F, h,
                               options.zero_tolerance);
}

template <int dim>
J2StateVerdicts<dim> analyse_j2_state(const StateAnalyser<dim>& analyser, const J2Plasticity& m,
                                      const Mat<dim>& F, const J2State& h, double zero_tolerance) {
  J2StateVerdicts<dim> v;
  v.pair = j2_point_pair(m, embed_in_3d<dim, double>(F), h);
  const double density = analyser.spec().density;
  auto verdicts = [&](const J2Point& p, StateResult<dim>& method, StateResult<dim>& material) {
    method = analyser.analyse(F, p);
    material = exact_state<dim>(p, density, F, zero_tolerance);
  };
  verdicts(v.pair.loading, v.loading, v.loading_material);
  verdicts(v.pair.unloading, v.unloading, v.unloading_material);
  return v;
}

template void require_history_carrying<2>(const DiscretisationSpec&, const Material&,
                                          const Mat<2>&);
template void require_history_carrying<3>(const DiscretisationSpec&, const Material&,
                                          const Mat<3>&);
template J2StateVerdicts<2> analyse_j2_state<2>(const DiscretisationSpec&, const J2Plasticity&,
                                                const Mat<2>&, const J2State&,
                                                const StabilityOptions&);
template J2StateVerdicts<3> analyse_j2_state<3>(const DiscretisationSpec&, const J2Plasticity&,
                                                const Mat<3>&, const J2State&,
                                                const StabilityOptions&);
template J2StateVerdicts<2> analyse_j2_state<2>(const StateAnalyser<2>&, const J2Plasticity&,
                                                const Mat<2>&, const J2State&, double);
template J2StateVerdicts<3> analyse_j2_state<3>(const StateAnalyser<3>&, const J2Plasticity&,
                                                const Mat<3>&, const J2State&, double);

} // namespace mfstab
