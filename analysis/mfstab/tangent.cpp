#include "mfstab/tangent.hpp"

#include <unsupported/Eigen/AutoDiff>

#include <algorithm>

namespace mfstab {

namespace {
using Derivatives = Eigen::Matrix<double, 8, 1>; // one chunk of forward-mode directions
using AD = Eigen::AutoDiffScalar<Derivatives>;
constexpr int chunk = 8;
} // namespace

template <int dim>
std::vector<int> quadrature_sources(const InternalForce<dim>& force, std::size_t q,
                                    const Configuration<dim>& c,
                                    const NeighbourSearch<dim>* search) {
  const ParticleModel<dim>& m = force.model();
  const ReferenceStencil<dim>& st = force.stencil(q);
  if (force.settings().frame == KernelFrame::lagrangian) return st.particle;
  std::vector<int> dofs;
  if (m.quadrature[q].is_stress_point())
    dofs = st.particle;
  else
    dofs.push_back(m.quadrature[q].particle);
  auto value_pos = [&](int J) -> const Vec<dim>& { return c.x[J]; };
  const Vec<dim> xq =
      force.template quadrature_position<double>(q, value_pos, c.cell_deformation * m.box.cell);
  search->for_each_within(xq, [&](int j, const Vec<dim>&, const Eigen::Matrix<int, dim, 1>&) {
    if (std::find(dofs.begin(), dofs.end(), j) == dofs.end()) dofs.push_back(j);
  });
  return dofs;
}

template <int dim>
LocalTangent<dim>
quadrature_tangent(const InternalForce<dim>& force, std::size_t q, const Configuration<dim>& c,
                   const NeighbourSearch<dim>* search, TangentScratch& scratch, int only_receiver) {
  LocalTangent<dim> t;
  t.sources = quadrature_sources<dim>(force, q, c, search);
  std::vector<int>& slot = scratch.slot;
  if (slot.size() < c.x.size()) slot.assign(c.x.size(), -1);
  for (std::size_t k = 0; k < t.sources.size(); ++k)
    slot[t.sources[k]] = static_cast<int>(k);
  const int ndof = static_cast<int>(t.sources.size()) * dim;
  QuadratureContribution<dim, AD> qc;
  for (int first = 0; first < ndof; first += chunk) {
    // derivative slot s <-> unknown first + s = (source (first + s) / dim, component (first + s) %
    // dim)
    auto pos = [&](int J) {
      Vec<dim, AD> x;
      for (int a = 0; a < dim; ++a) {
        x(a) = AD(c.x[J](a), Derivatives::Zero());
        const int s = slot[J] * dim + a - first;
        if (slot[J] >= 0 && s >= 0 && s < chunk) x(a).derivatives()(s) = 1.0;
      }
      return x;
    };
    force.template contribution<AD>(q, pos, c, search, qc);
    if (first == 0) {
      t.receivers = qc.particle;
      t.blocks.assign(t.receivers.size() * t.sources.size(), Mat<dim>::Zero());
    }
    for (std::size_t r = 0; r < qc.particle.size(); ++r) {
      if (only_receiver >= 0 && qc.particle[r] != only_receiver) continue;
      for (int s = 0; s < chunk && first + s < ndof; ++s) {
        const int src = (first + s) / dim, b = (first + s) % dim;
        for (int a = 0; a < dim; ++a)
          t.blocks[r * t.sources.size() + src](a, b) += qc.force[r](a).derivatives()(s);
      }
    }
  }
  for (int J : t.sources)
    slot[J] = -1;
  return t;
}

template LocalTangent<1> quadrature_tangent<1>(const InternalForce<1>&, std::size_t,
                                               const Configuration<1>&, const NeighbourSearch<1>*,
                                               TangentScratch&, int);
template LocalTangent<2> quadrature_tangent<2>(const InternalForce<2>&, std::size_t,
                                               const Configuration<2>&, const NeighbourSearch<2>*,
                                               TangentScratch&, int);
template LocalTangent<3> quadrature_tangent<3>(const InternalForce<3>&, std::size_t,
                                               const Configuration<3>&, const NeighbourSearch<3>*,
                                               TangentScratch&, int);
template std::vector<int> quadrature_sources<1>(const InternalForce<1>&, std::size_t,
                                                const Configuration<1>&, const NeighbourSearch<1>*);
template std::vector<int> quadrature_sources<2>(const InternalForce<2>&, std::size_t,
                                                const Configuration<2>&, const NeighbourSearch<2>*);
template std::vector<int> quadrature_sources<3>(const InternalForce<3>&, std::size_t,
                                                const Configuration<3>&, const NeighbourSearch<3>*);

} // namespace mfstab
