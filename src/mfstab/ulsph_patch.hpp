// A periodic patch of the rate-form SPH (ulsph_rates.hpp): the particles, their neighbour lists,
// the evaluation of every rate (the solver's), the same rates as a rate operator
// (rate_operator.hpp: the analysis differentiates it), and the uniformly prestressed lattice.
//
// The periodic cell is fixed in the current configuration, as PySPH's DomainManager box: positions
// leave it and are wrapped back (wrap_positions), every pair sees its minimal image. Every quantity
// of a neighbour (x, v, rho, S and the p, R derived from them) is that of the current evaluation:
// PySPH with its ghosts' pressure and artificial stress recomputed (the harness's fixed groups),
// not its stock groups, whose ghosts carry p and R one stage old (SCHEME.md section 7).
#pragma once

#include "mfstab/particle_model.hpp"
#include "mfstab/rate_operator.hpp"
#include "mfstab/ulsph_rates.hpp"

#include <functional>
#include <vector>

namespace mfstab {

template <int dim>
struct UlsphPatch {
  PeriodicBox<dim> box;     // periodic in every direction, current configuration (m)
  std::vector<double> mass; // kg (2D: kg per m of thickness)
  int particles() const { return static_cast<int>(mass.size()); }
};

template <int dim>
using UlsphNeighbourLists = std::vector<std::vector<UlsphNeighbour<dim>>>;

/// Each particle's neighbours within the kernel support at the positions of y (itself excluded).
/// InvalidInput when the support exceeds half the cell's width (a particle would be seen twice).
template <int dim>
UlsphNeighbourLists<dim> ulsph_neighbours(const UlsphModel<dim>& model,
                                          const UlsphPatch<dim>& patch, const Eigen::VectorXd& y);

/// dy/dt of every particle, the viscosity switched as the settings say: p, sigma/rho^2 and R once
/// per particle, then particle_rate. What the solver integrates.
template <int dim>
void ulsph_rates(const UlsphModel<dim>& model, const UlsphPatch<dim>& patch,
                 const Eigen::VectorXd& y, Eigen::VectorXd& dydt);

/// Positions wrapped into the periodic cell (fractional coordinates in [0, 1)).
template <int dim>
void wrap_positions(const UlsphPatch<dim>& patch, Eigen::VectorXd& y);

/// The viscosity's pair weight w_ab of particle a's neighbour `slot`, given the plain value of
/// v_ab . x_ab (m^2/s).
using PairWeightRule = std::function<double(int a, std::size_t slot, double v_dot_x)>;
/// The switch of the settings: approaching, 1 if v_ab . x_ab < 0 else 0; always, 1.
PairWeightRule settings_switch(const UlsphSettings& settings);

/// The rate function of the patch about the state y as a rate operator (rate_operator.hpp), the
/// neighbour lists taken at y, with the viscosity's pair weights of `weights`.
template <int dim>
class UlsphRateOperator {
public:
  static constexpr int dimension = dim;
  static constexpr int unknowns = UlsphLayout<dim>::unknowns;
  UlsphRateOperator(const UlsphModel<dim>& model, const UlsphPatch<dim>& patch,
                    const Eigen::VectorXd& y, PairWeightRule weights);
  int particles() const { return patch_.particles(); }
  /// a and its neighbours; DegenerateDiscretisation if a neighbour is seen through two images.
  std::vector<RateSource<dim>> sources(int a) const;
  const UlsphNeighbourLists<dim>& neighbours() const { return neighbours_; }
  const UlsphModel<dim>& model() const { return model_; }

  template <class S, class StateOf>
  UlsphVector<dim, S> rate(int a, StateOf&& state_of) const {
    const std::vector<UlsphNeighbour<dim>>& nb = neighbours_[a];
    std::vector<UlsphParticleState<dim, S>> local(nb.size() + 1);
    std::vector<UlsphDerived<dim, S>> derived(nb.size() + 1);
    std::vector<int> slot(patch_.particles(), -1);
    for (std::size_t k = 0; k <= nb.size(); ++k) {
      const int b = k == 0 ? a : nb[k - 1].b;
      slot[b] = static_cast<int>(k);
      local[k] = unpack_particle<dim, S>(state_of(b));
      derived[k] = derived_quantities<dim, S>(model_, local[k]);
    }
    return particle_rate<dim, S>(
        model_, patch_.mass, a, nb, [&](int b) -> const auto& { return local[slot[b]]; },
        [&](int b) -> const auto& { return derived[slot[b]]; },
        [&](std::size_t s, double vx) { return weights_(a, s, vx); });
  }

private:
  UlsphModel<dim> model_;
  UlsphPatch<dim> patch_;
  UlsphNeighbourLists<dim> neighbours_;
  std::vector<Vec<dim>> x_; // positions at the state of construction (m)
  PairWeightRule weights_;
};

/// A uniform state at rest: density and deviatoric stress.
struct UlsphUniformState {
  double rho; // kg/m^3
  Mat3 dev;   // S (Pa)
};

/// The state that PySPH's continuum equations reach along the rotation-free straight stretch path
/// to F (SCHEME.md section 10): rho = rho_ref / J, S = 2G dev(ln V), V = (F F^T)^(1/2), so that
/// p = K (1/J - 1) and sigma = S - p I. In 2D plane strain (F_zz = 1). InvalidInput if det F <= 0.
template <int dim>
UlsphUniformState prestressed_state(const UlsphSettings& settings, const Mat<dim>& F);

/// cells^dim particles at rest at the cell centres (i + 1/2) of the lattice whose cell vectors are
/// the columns of `lattice` (current configuration, m), in the uniform state, masses rho |det|;
/// particle index = i_0 + cells (i_1 + cells i_2).
template <int dim>
struct UlsphLattice {
  UlsphPatch<dim> patch;
  Eigen::VectorXd state;
  Mat<dim> lattice;
  int cells = 0;
};
template <int dim>
UlsphLattice<dim> uniform_lattice(const Mat<dim>& lattice, int cells, const UlsphUniformState& s);

/// The fewest cells per direction for which the support (times `margin`) fits in half the patch.
template <int dim>
int lattice_cells_needed(const UlsphModel<dim>& model, const Mat<dim>& lattice,
                         double margin = 1.0);

} // namespace mfstab
