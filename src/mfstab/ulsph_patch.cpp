#include "mfstab/ulsph_patch.hpp"

#include "mfstab/neighbour_search.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace mfstab {

namespace {

template <int dim>
std::vector<Vec<dim>> positions(const Eigen::VectorXd& y, int particles) {
  constexpr int m = UlsphLayout<dim>::unknowns;
  std::vector<Vec<dim>> x(particles);
  for (int a = 0; a < particles; ++a)
    x[a] = y.template segment<dim>(a * m + UlsphLayout<dim>::position);
  return x;
}

} // namespace

template <int dim>
UlsphNeighbourLists<dim> ulsph_neighbours(const UlsphModel<dim>& model,
                                          const UlsphPatch<dim>& patch, const Eigen::VectorXd& y) {
  const int n = patch.particles();
  if (y.size() != n * UlsphLayout<dim>::unknowns)
    throw InvalidInput("state of size " + std::to_string(y.size()) + " for " + std::to_string(n) +
                       " particles of " + std::to_string(UlsphLayout<dim>::unknowns) + " unknowns");
  const std::vector<Vec<dim>> x = positions<dim>(y, n);
  const NeighbourSearch<dim> search(x, patch.box, model.kernel.support());
  UlsphNeighbourLists<dim> lists(n);
  for (int a = 0; a < n; ++a)
    search.for_each_within(x[a], [&](int b, const Vec<dim>& d, const Eigen::Matrix<int, dim, 1>&) {
      if (b == a && d.squaredNorm() == 0.0) return;
      lists[a].push_back({b, d + x[a] - x[b]}); // x_b + shift = x_a + d
    });
  return lists;
}

PairWeightRule settings_switch(const UlsphSettings& settings) {
  if (settings.viscosity_switch == ViscositySwitch::always)
    return [](int, std::size_t, double) { return 1.0; };
  return [](int, std::size_t, double vx) { return vx < 0.0 ? 1.0 : 0.0; };
}

template <int dim>
void ulsph_rates(const UlsphModel<dim>& model, const UlsphPatch<dim>& patch,
                 const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
  constexpr int m = UlsphLayout<dim>::unknowns;
  const UlsphNeighbourLists<dim> lists = ulsph_neighbours<dim>(model, patch, y);
  const int n = patch.particles();
  std::vector<UlsphParticleState<dim, double>> state(n);
  std::vector<UlsphDerived<dim, double>> derived(n);
  for (int a = 0; a < n; ++a) {
    state[a] = unpack_particle<dim, double>(y.template segment<m>(a * m));
    derived[a] = derived_quantities<dim, double>(model, state[a]);
  }
  const bool switched = model.settings.viscosity_switch == ViscositySwitch::approaching;
  dydt.resize(y.size());
  for (int a = 0; a < n; ++a)
    dydt.template segment<m>(a * m) = particle_rate<dim, double>(
        model, patch.mass, a, lists[a], [&](int b) -> const auto& { return state[b]; },
        [&](int b) -> const auto& { return derived[b]; },
        [&](std::size_t, double vx) { return !switched || vx < 0.0 ? 1.0 : 0.0; });
}

template <int dim>
void wrap_positions(const UlsphPatch<dim>& patch, Eigen::VectorXd& y) {
  constexpr int m = UlsphLayout<dim>::unknowns;
  const Mat<dim> inverse = patch.box.cell.inverse();
  for (int a = 0; a < patch.particles(); ++a) {
    auto x = y.template segment<dim>(a * m + UlsphLayout<dim>::position);
    Vec<dim> s = inverse * x;
    for (int i = 0; i < dim; ++i)
      s(i) -= std::floor(s(i));
    x = patch.box.cell * s;
  }
}

template <int dim>
UlsphRateOperator<dim>::UlsphRateOperator(const UlsphModel<dim>& model,
                                          const UlsphPatch<dim>& patch, const Eigen::VectorXd& y,
                                          PairWeightRule weights)
    : model_(model), patch_(patch), neighbours_(ulsph_neighbours<dim>(model, patch, y)),
      x_(positions<dim>(y, patch.particles())), weights_(std::move(weights)) {}

template <int dim>
std::vector<RateSource<dim>> UlsphRateOperator<dim>::sources(int a) const {
  std::vector<RateSource<dim>> s{{a, Vec<dim>::Zero()}};
  const std::vector<UlsphNeighbour<dim>>& nb = neighbours_[a];
  for (std::size_t k = 0; k < nb.size(); ++k) {
    for (const RateSource<dim>& seen : s)
      if (seen.particle == nb[k].b)
        throw DegenerateDiscretisation("particle " + std::to_string(nb[k].b) +
                                       " is seen twice by particle " + std::to_string(a) +
                                       " (through two periodic images): the patch is too small");
    s.push_back({nb[k].b, x_[nb[k].b] + nb[k].shift - x_[a]});
  }
  return s;
}

template <int dim>
UlsphUniformState prestressed_state(const UlsphSettings& settings, const Mat<dim>& F) {
  settings.validate();
  Mat3 F3 = Mat3::Identity();
  F3.template topLeftCorner<dim, dim>() = F;
  const double J = F3.determinant();
  if (!(J > 0.0) || !std::isfinite(J))
    throw InvalidInput("det F = " + num(J) + ": must be positive and finite");
  const Eigen::SelfAdjointEigenSolver<Mat3> b(F3 * F3.transpose()); // V^2 = F F^T
  const Vec3 log_stretch = 0.5 * b.eigenvalues().array().log().matrix();
  const Mat3 log_V = b.eigenvectors() * log_stretch.asDiagonal() * b.eigenvectors().transpose();
  UlsphUniformState s;
  s.rho = settings.reference_density / J;
  s.dev = 2.0 * settings.shear_modulus() * (log_V - log_V.trace() / 3.0 * Mat3::Identity());
  return s;
}

template <int dim>
UlsphLattice<dim> uniform_lattice(const Mat<dim>& lattice, int cells, const UlsphUniformState& s) {
  constexpr int m = UlsphLayout<dim>::unknowns;
  if (cells < 1) throw InvalidInput("lattice cells = " + std::to_string(cells) + ": allowed >= 1");
  const double volume = std::abs(lattice.determinant());
  if (!(volume > 0.0)) throw InvalidInput("lattice cell vectors are not independent");
  UlsphLattice<dim> out;
  out.lattice = lattice;
  out.cells = cells;
  out.patch.box.cell = cells * lattice;
  out.patch.box.periodic.fill(true);
  int n = 1;
  for (int i = 0; i < dim; ++i)
    n *= cells;
  out.patch.mass.assign(n, s.rho * volume);
  out.state.resize(n * m);
  for (int a = 0; a < n; ++a) {
    Vec<dim> index;
    for (int i = 0, rest = a; i < dim; ++i, rest /= cells)
      index(i) = rest % cells + 0.5;
    out.state.template segment<m>(a * m) =
        pack_particle<dim, double>(lattice * index, Vec<dim>::Zero(), s.rho, s.dev);
  }
  return out;
}

template <int dim>
int lattice_cells_needed(const UlsphModel<dim>& model, const Mat<dim>& lattice, double margin) {
  const Mat<dim> inverse = lattice.inverse();
  int cells = 3;
  for (int i = 0; i < dim; ++i) {
    const double width = 1.0 / inverse.row(i).norm(); // perpendicular width of one cell
    cells = std::max(cells, static_cast<int>(std::ceil(2.0 * margin * model.kernel.support() /
                                                       width * (1.0 + 1e-12))) +
                                1);
  }
  return cells;
}

#define MFSTAB_ULSPH_PATCH(dim)                                                                    \
  template UlsphNeighbourLists<dim> ulsph_neighbours<dim>(                                         \
      const UlsphModel<dim>&, const UlsphPatch<dim>&, const Eigen::VectorXd&);                     \
  template void ulsph_rates<dim>(const UlsphModel<dim>&, const UlsphPatch<dim>&,                   \
                                 const Eigen::VectorXd&, Eigen::VectorXd&);                        \
  template void wrap_positions<dim>(const UlsphPatch<dim>&, Eigen::VectorXd&);                     \
  template class UlsphRateOperator<dim>;                                                           \
  template UlsphUniformState prestressed_state<dim>(const UlsphSettings&, const Mat<dim>&);        \
  template UlsphLattice<dim> uniform_lattice<dim>(const Mat<dim>&, int, const UlsphUniformState&); \
  template int lattice_cells_needed<dim>(const UlsphModel<dim>&, const Mat<dim>&, double);
MFSTAB_ULSPH_PATCH(2)
MFSTAB_ULSPH_PATCH(3)
#undef MFSTAB_ULSPH_PATCH

} // namespace mfstab
