#include "mfstab/ulsph_analysis.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

std::string to_string(ViscosityLinearisation v) {
  switch (v) {
  case ViscosityLinearisation::always_on:
    return "always-on";
  case ViscosityLinearisation::half:
    return "half";
  case ViscosityLinearisation::pattern:
    return "pattern";
  }
  return "?";
}

ViscosityLinearisation viscosity_linearisation_from_string(const std::string& name) {
  for (ViscosityLinearisation v : {ViscosityLinearisation::always_on, ViscosityLinearisation::half,
                                   ViscosityLinearisation::pattern})
    if (to_string(v) == name) return v;
  throw InvalidInput("viscosity linearisation '" + name +
                     "': allowed are always-on, half, pattern");
}

template <int dim>
UlsphAnalyser<dim>::UlsphAnalyser(const UlsphSettings& settings, const Mat<dim>& lattice,
                                  const UlsphUniformState& state)
    : model_(settings) {
  if (!(state.rho > 0.0) || !std::isfinite(state.rho))
    throw InvalidInput("density = " + num(state.rho) + " kg/m^3: must be positive");
  if (!(std::abs(lattice.determinant()) > 0.0))
    throw InvalidInput("lattice cell vectors are not independent");
  lattice_ = uniform_lattice<dim>(lattice, lattice_cells_needed<dim>(model_, lattice), state);
}

template <int dim>
BlochOperator<dim> UlsphAnalyser<dim>::with_weights(PairWeightRule rule) const {
  const UlsphRateOperator<dim> op(model_, lattice_.patch, lattice_.state, std::move(rule));
  BlochOperator<dim> out = bloch_operator(op, lattice_.state, 0, lattice_.lattice);
  out.rest_roots = UlsphLayout<dim>::unknowns - 2 * dim;
  out.kicked.assign(UlsphLayout<dim>::unknowns, false);
  for (int i = 0; i < dim; ++i)
    out.kicked[UlsphLayout<dim>::velocity + i] = true;
  return out;
}

template <int dim>
BlochOperator<dim> UlsphAnalyser<dim>::bloch(ViscosityLinearisation v) const {
  if (v == ViscosityLinearisation::pattern)
    throw InvalidInput("the pattern linearisation needs a mode: use bloch_on_pattern");
  const double w = v == ViscosityLinearisation::half ? 0.5 : 1.0;
  return with_weights([w](int, std::size_t, double) { return w; });
}

template <int dim>
BlochOperator<dim> UlsphAnalyser<dim>::bloch_on_pattern(const Vec<dim>& xi,
                                                        const Vec<dim>& g) const {
  for (int i = 0; i < dim; ++i)
    if (!(std::abs(xi(i)) <= 1.0) || std::abs(xi(i) - std::round(xi(i))) > 1e-12)
      throw InvalidInput("pattern linearisation at xi = " + format_point(xi) +
                         ": every component must be -1, 0 or 1 (a zone-boundary mode)");
  if (!(g.norm() > 0.0)) throw InvalidInput("pattern linearisation: zero velocity direction");
  // Particle 0 (phase +1) and its neighbour at lattice offset n (phase cos(pi xi.n) = +-1):
  // dv_0b = g (1 - phase), x_0b = -offset; the pair approaches iff dv_0b . x_0b < 0 (weight 1,
  // else 0; 1/2 where dv_0b . x_0b = 0, a pair on the switch's kink whose linear force on the mode
  // vanishes, so that b and -b stay symmetric). Only particle 0's rate is differentiated, so only
  // its pairs need a weight.
  const UlsphNeighbourLists<dim> lists =
      ulsph_neighbours<dim>(model_, lattice_.patch, lattice_.state);
  const Mat<dim> inverse = lattice_.lattice.inverse();
  constexpr int m = UlsphLayout<dim>::unknowns;
  std::vector<double> weight;
  for (const UlsphNeighbour<dim>& nb : lists[0]) {
    const Vec<dim> x0 = lattice_.state.template segment<dim>(0);
    const Vec<dim> offset = lattice_.state.template segment<dim>(nb.b * m) + nb.shift - x0;
    const double phase = std::round(std::cos(std::acos(-1.0) * xi.dot(inverse * offset)));
    const double approach = (1.0 - phase) * g.dot(-offset); // dv_0b . x_0b / |g|-ish
    if (std::abs(approach) <= 1e-12 * g.norm() * offset.norm())
      weight.push_back(0.5); // dv_0b normal to the bond (or zero): no linear force on this mode
    else
      weight.push_back(approach < 0.0 ? 1.0 : 0.0);
  }
  return with_weights(
      [weight](int a, std::size_t slot, double) { return a == 0 ? weight[slot] : 0.0; });
}

template <int dim>
RateStabilityResult<dim> UlsphAnalyser<dim>::analyse(ViscosityLinearisation v,
                                                     const RateStabilityOptions& options) const {
  return analyse_rates<dim>(bloch(v), reference_speed(), options);
}

template <int dim>
double UlsphAnalyser<dim>::reference_speed() const {
  return std::sqrt(model_.G / model_.rho_ref);
}

template <int dim>
double UlsphAnalyser<dim>::uniform_state_residual() const {
  constexpr int m = UlsphLayout<dim>::unknowns;
  Eigen::VectorXd rate;
  ulsph_rates<dim>(model_, lattice_.patch, lattice_.state, rate);
  const double c = model_.settings.longitudinal_speed(), dx = model_.settings.spacing;
  const double rho = lattice_.state(UlsphLayout<dim>::density);
  double worst = 0.0;
  for (int i = 0; i < rate.size(); ++i) {
    const int u = i % m;
    const double scale = u < dim        ? c
                         : u < 2 * dim  ? c * c / dx
                         : u == 2 * dim ? rho * c / dx
                                        : rho * c * c * c / dx;
    worst = std::max(worst, std::abs(rate(i)) / scale);
  }
  return worst;
}

template <int dim>
std::vector<std::complex<double>> polarised_roots(const BlochOperator<dim>& op, const Vec<dim>& xi,
                                                  const Vec<dim>& g, double length, double speed,
                                                  double density, double stress) {
  ComplexDynMat vectors;
  const std::vector<std::complex<double>> roots = rate_roots(op, xi, &vectors);
  const Vec<dim> e = g.normalized();
  std::vector<std::complex<double>> out;
  for (std::size_t r = 0; r < roots.size(); ++r) {
    const Eigen::VectorXcd u = vectors.col(static_cast<Eigen::Index>(r));
    const Eigen::VectorXcd x = u.head(dim) / length, v = u.segment(dim, dim) / speed;
    const double motion = x.squaredNorm() + v.squaredNorm();
    const double rest = std::norm(u(2 * dim) / density) +
                        u.tail(op.unknowns - 2 * dim - 1).squaredNorm() / (stress * stress);
    std::complex<double> along_x = 0.0, along_v = 0.0;
    for (int i = 0; i < dim; ++i)
      along_x += e(i) * x(i), along_v += e(i) * v(i);
    if (motion > rest && std::norm(along_x) + std::norm(along_v) > 0.5 * motion)
      out.push_back(roots[r]);
  }
  return out;
}

template class UlsphAnalyser<2>;
template class UlsphAnalyser<3>;
template std::vector<std::complex<double>> polarised_roots<2>(const BlochOperator<2>&,
                                                              const Vec<2>&, const Vec<2>&, double,
                                                              double, double, double);
template std::vector<std::complex<double>> polarised_roots<3>(const BlochOperator<3>&,
                                                              const Vec<3>&, const Vec<3>&, double,
                                                              double, double, double);

} // namespace mfstab
