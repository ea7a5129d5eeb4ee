#include "mfstab/dispersion.hpp"

#include "mfstab/tangent.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mfstab {

template <int dim>
int patch_cells_needed(const DiscretisationSpec& spec, const Mat<dim>& F) {
  const double alpha = spec.kernel.support_ratio;
  double reach = 2.0 * alpha + 1.0; // in units of h, Lagrangian: two supports plus a cell
  double current_width_needed = 0.0;
  if (spec.kernel.frame == KernelFrame::eulerian) {
    // smallest singular value of F: sqrt of the least eigenvalue of F^T F
    const Mat<dim> C = F.transpose() * F;
    const double smin = std::sqrt(Eigen::SelfAdjointEigenSolver<Mat<dim>>(C).eigenvalues()(0));
    const double Rc = current_support_ratio<dim>(spec.kernel, F);
    reach = Rc / smin + std::max(Rc / smin, alpha) + 1.0;
    current_width_needed = 2.0 * Rc / smin;
  }
  const int n =
      static_cast<int>(std::ceil(std::max(2.0 * reach + 1.0, current_width_needed + 1.0)));
  return std::max(n, 3);
}

namespace {

// Minimal-image reference offset of particle J from particle 0.
template <int dim>
Vec<dim> reference_offset(const ParticleModel<dim>& m, int J) {
  return minimal_image<dim>(m.box.cell, m.X[J] - m.X[0]);
}

// Whether reference position X lies in the patch's first lattice cell [0, h)^dim.
template <int dim>
bool in_first_cell(const Vec<dim>& X, double h) {
  for (int a = 0; a < dim; ++a)
    if (!(X(a) / h >= -1e-9 && X(a) / h < 1.0 - 1e-9)) return false;
  return true;
}

} // namespace

template <int dim>
std::vector<StiffnessBlock<dim>> stiffness_blocks(const DiscretisationSpec& spec,
                                                  const Material& material, const Mat<dim>& F) {
  spec.validate();
  const int cells = patch_cells_needed<dim>(spec, F);
  const InternalForce<dim> force(periodic_patch<dim>(spec, cells), spec.kernel, material);
  return stiffness_blocks<dim>(force, F);
}

template <int dim>
std::vector<StiffnessBlock<dim>> stiffness_blocks(const InternalForce<dim>& force,
                                                  const Mat<dim>& F) {
  // By the lattice's translation symmetry (one particle per cell, homogeneous state), the block
  // d f_r / d x_s that a quadrature point of any cell contributes is that of the translated point
  // in the first cell: K_0J = sum over the first cell's points q and their (receiver r, source s)
  // pairs with X_s - X_r = X_J - X_0 (minimal image). Only the first cell's points are
  // differentiated, each for all its receivers.
  const ParticleModel<dim>& m = force.model();
  const double h = m.spacing;
  const Configuration<dim> cfg = homogeneous_configuration(m, F);
  std::optional<NeighbourSearch<dim>> search;
  const bool eulerian = force.settings().frame == KernelFrame::eulerian;
  if (eulerian) search.emplace(force.current_search(cfg));

  // particle index by lattice coordinate (mod the patch's cells)
  std::array<int, dim> cells{};
  for (int a = 0; a < dim; ++a)
    cells[a] = static_cast<int>(std::lround(m.box.cell(a, a) / h));
  auto wrap = [&](const Eigen::Matrix<int, dim, 1>& n) {
    long flat = 0;
    for (int a = dim - 1; a >= 0; --a)
      flat = flat * cells[a] + ((n(a) % cells[a]) + cells[a]) % cells[a];
    return flat;
  };
  const std::size_t np = m.num_particles();
  std::vector<int> particle_at(np, -1);
  for (std::size_t J = 0; J < np; ++J) {
    const Eigen::Matrix<int, dim, 1> n = (m.X[J] / h).array().round().template cast<int>();
    particle_at[wrap(n)] = static_cast<int>(J);
  }
  std::vector<Mat<dim>> K(np, Mat<dim>::Zero());
  TangentScratch scratch;
  for (std::size_t q = 0; q < m.quadrature.size(); ++q) {
    if (!in_first_cell<dim>(m.quadrature[q].X, h)) continue;
    const LocalTangent<dim> t =
        quadrature_tangent<dim>(force, q, cfg, eulerian ? &*search : nullptr, scratch, -1);
    for (std::size_t r = 0; r < t.receivers.size(); ++r)
      for (std::size_t s = 0; s < t.sources.size(); ++s) {
        const Vec<dim> d = minimal_image<dim>(m.box.cell, m.X[t.sources[s]] - m.X[t.receivers[r]]);
        const Eigen::Matrix<int, dim, 1> n = (d / h).array().round().template cast<int>();
        K[particle_at[wrap(n)]] += t.blocks[r * t.sources.size() + s];
      }
  }
  std::vector<StiffnessBlock<dim>> blocks;
  for (std::size_t J = 0; J < np; ++J)
    if (K[J].cwiseAbs().maxCoeff() > 0.0) {
      const Vec<dim> d = reference_offset(m, int(J));
      const Eigen::Matrix<int, dim, 1> n = (d / h).array().round().template cast<int>();
      blocks.push_back({d, n, K[J]});
    }
  return blocks;
}

template <int dim>
Vec<dim> base_state_residual(const DiscretisationSpec& spec, const Material& material,
                             const Mat<dim>& F) {
  const int cells = patch_cells_needed<dim>(spec, F);
  const InternalForce<dim> force(periodic_patch<dim>(spec, cells), spec.kernel, material);
  return force.assemble(homogeneous_configuration(force.model(), F))[0];
}

template <int dim>
std::vector<CellPointState<dim>> cell_point_states(const DiscretisationSpec& spec,
                                                   const Material& material, const Mat<dim>& F) {
  spec.validate();
  const int cells = patch_cells_needed<dim>(spec, F);
  const InternalForce<dim> force(periodic_patch<dim>(spec, cells), spec.kernel, material);
  std::vector<Vec<dim>> f;
  std::vector<Mat<dim>> Fq, Pq;
  force.assemble(homogeneous_configuration(force.model(), F), f, &Fq, &Pq);
  std::vector<CellPointState<dim>> out;
  const ParticleModel<dim>& m = force.model();
  for (std::size_t q = 0; q < m.quadrature.size(); ++q) {
    if (in_first_cell<dim>(m.quadrature[q].X, spec.spacing))
      out.push_back({m.quadrature[q].is_stress_point(), m.quadrature[q].X, m.quadrature[q].volume,
                     Fq[q], Pq[q]});
  }
  return out;
}

template <int dim>
ComplexMat<dim> dispersion_matrix(const std::vector<StiffnessBlock<dim>>& blocks,
                                  const Vec<dim>& k) {
  using C = std::complex<double>;
  if (blocks.empty()) return ComplexMat<dim>::Zero();
  // exp(i k.d) = prod_a z_a^n_a with z_a = exp(i k_a h): two sincos per k instead of one per block
  double h = 0.0; // lattice spacing, from any block off the origin
  int nmax = 0;
  for (const auto& b : blocks) {
    const int n = b.lattice.cwiseAbs().maxCoeff();
    if (n > 0 && h == 0.0) h = b.offset.norm() / b.lattice.template cast<double>().norm();
    nmax = std::max(nmax, n);
  }
  std::array<std::vector<C>, dim> power;
  for (int a = 0; a < dim; ++a) {
    power[a].assign(2 * nmax + 1, C(1.0));
    const C z(std::cos(k(a) * h), std::sin(k(a) * h));
    for (int n = 1; n <= nmax; ++n) {
      power[a][nmax + n] = power[a][nmax + n - 1] * z;
      power[a][nmax - n] = std::conj(power[a][nmax + n]);
    }
  }
  ComplexMat<dim> D = ComplexMat<dim>::Zero();
  for (const StiffnessBlock<dim>& b : blocks) {
    C phase(1.0);
    for (int a = 0; a < dim; ++a)
      phase *= power[a][nmax + b.lattice(a)];
    D += b.K.template cast<C>() * phase;
  }
  return D;
}

template <int dim>
LagrangianSymbol<dim>::LagrangianSymbol(const DiscretisationSpec& spec) {
  if (spec.kernel.stabilisation > 0.0)
    throw InvalidInput(
        "the Lagrangian symbol with stabilisation alpha = " + num(spec.kernel.stabilisation) +
        " needs the material (its shear modulus scales the term)");
  build(spec, PaperHyperelastic{});
}

template <int dim>
LagrangianSymbol<dim>::LagrangianSymbol(const DiscretisationSpec& spec, const Material& material) {
  build(spec, material);
}

template <int dim>
void LagrangianSymbol<dim>::build(const DiscretisationSpec& spec, const Material& material) {
  spec.validate();
  if (spec.kernel.pair_penalty.active())
    throw InvalidInput("the Lagrangian symbol (closed form) with the pair penalty " +
                       to_string(spec.kernel.pair_penalty.kind) +
                       ": not offered (the term is not in it); use the general path");
  DiscretisationSpec lag = spec;
  lag.kernel.frame = KernelFrame::lagrangian;
  const int cells = patch_cells_needed<dim>(lag, Mat<dim>::Identity());
  // The stencils of the patch's first cell [0, h)^dim are those of every cell.
  const InternalForce<dim> force(periodic_patch<dim>(lag, cells), lag.kernel, material);
  const ParticleModel<dim>& m = force.model();
  const NonAffineStabilisation<dim>& stab = force.stabilisation();
  stabilised_ = stab.active();
  const bool one_group = lag.kernel.gradient == GradientKind::corrected; // C_s = 0 for all s
  for (std::size_t q = 0; q < m.quadrature.size(); ++q) {
    if (!in_first_cell<dim>(m.quadrature[q].X, spec.spacing)) continue;
    const ReferenceStencil<dim>& st = force.stencil(q);
    if (!one_group || groups_.empty()) groups_.push_back(st.deformation_offset);
    Point p;
    p.volume = m.quadrature[q].volume, p.offset = st.offset, p.grad = st.grad;
    p.group = groups_.size() - 1, p.X = m.quadrature[q].X;
    // the particles the point's stencil reaches, by their (unwrapped) reference positions: the
    // cell's points share most of them, so each phase factor is computed once per k
    for (const Vec<dim>& d : st.offset) {
      const Vec<dim> Y = p.X + d;
      std::size_t site = 0;
      while (site < sites_.size() && (sites_[site] - Y).norm() > 1e-9 * spec.spacing)
        ++site;
      if (site == sites_.size()) sites_.push_back(Y);
      p.site.push_back(site);
    }
    if (stabilised_) {
      p.w = st.w;
      for (const Vec<dim>& d : st.offset)
        p.d.push_back(d - stab.centroid(q));
      p.stabilisation = stab.coefficient(q);
    }
    points_.push_back(std::move(p));
  }
}

template <int dim>
std::vector<ComplexVec<dim>> LagrangianSymbol<dim>::beta(const Vec<dim>& k) const {
  // beta_s = sum_J g_J e^{i k.(X_J - X_s)} = e^{-i k.X_s} sum_J g_J e^{i k.X_J}
  std::vector<std::complex<double>> site_phase(sites_.size());
  for (std::size_t j = 0; j < sites_.size(); ++j)
    site_phase[j] = std::polar(1.0, k.dot(sites_[j]));
  std::vector<ComplexVec<dim>> b(points_.size(), ComplexVec<dim>::Zero());
  for (std::size_t s = 0; s < points_.size(); ++s) {
    const Point& p = points_[s];
    ComplexVec<dim> sum = ComplexVec<dim>::Zero();
    for (std::size_t J = 0; J < p.grad.size(); ++J)
      sum += p.grad[J].template cast<std::complex<double>>() * site_phase[p.site[J]];
    b[s] = std::polar(1.0, -k.dot(p.X)) * sum;
  }
  return b;
}

template <int dim>
std::vector<ComplexMat<dim>> LagrangianSymbol<dim>::moments(const Vec<dim>& k) const {
  const std::vector<ComplexVec<dim>> b = beta(k);
  std::vector<ComplexMat<dim>> B(groups_.size(), ComplexMat<dim>::Zero());
  for (std::size_t s = 0; s < points_.size(); ++s)
    B[points_[s].group] += points_[s].volume * (b[s].conjugate() * b[s].transpose());
  if (stabilised_)
    B.push_back(ComplexMat<dim>::Identity() * std::complex<double>(stabilisation(k)));
  return B;
}

template <int dim>
double LagrangianSymbol<dim>::stabilisation(const Vec<dim>& k) const {
  if (!stabilised_) return 0.0;
  // per point: phi_J = e^{i k.X_J}, a = sum_K N_K phi_K, b = sum_K g_K phi_K; the residual of the
  // plane wave at J is phi_J - a - d_J . b (stabilisation.hpp), its squares weighted by N_J
  using C = std::complex<double>;
  std::vector<C> phase(sites_.size());
  for (std::size_t j = 0; j < sites_.size(); ++j)
    phase[j] = std::polar(1.0, k.dot(sites_[j]));
  double sigma = 0.0;
  for (const Point& p : points_) {
    C a = 0.0;
    ComplexVec<dim> b = ComplexVec<dim>::Zero();
    for (std::size_t J = 0; J < p.site.size(); ++J) {
      a += p.w[J] * phase[p.site[J]];
      b += p.grad[J].template cast<C>() * phase[p.site[J]];
    }
    double squares = 0.0;
    for (std::size_t J = 0; J < p.site.size(); ++J)
      squares += p.w[J] * std::norm(phase[p.site[J]] - a - p.d[J].template cast<C>().dot(b));
    sigma += p.stabilisation * squares;
  }
  return sigma;
}

template <int dim>
Mat<dim> LagrangianSymbol<dim>::group_deformation(std::size_t g, const Mat<dim>& F) const {
  const Mat<dim>& C = groups_.at(g);
  if (C.isZero(0.0)) return F; // corrected gradients: exactly F
  return F * (Mat<dim>::Identity() - C) + C;
}

template <int dim>
std::vector<Tensor4<3>> LagrangianSymbol<dim>::tangents(const Material& material,
                                                        const Mat<dim>& F) const {
  std::vector<Tensor4<3>> A;
  A.reserve(groups_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const Mat<dim> Fg = group_deformation(g, F);
    if (!(Fg.determinant() > 0.0))
      throw DegenerateDiscretisation("det F = " + num(Fg.determinant()) +
                                     " at a quadrature point of the lattice cell (F_s = F (I - "
                                     "C_s) + C_s): must be positive");
    A.push_back(tangent_moduli(material, embed_in_3d<dim, double>(Fg), dim));
  }
  return A;
}

template <int dim>
ComplexMat<dim> LagrangianSymbol<dim>::matrix(const std::vector<Tensor4<3>>& A,
                                              const std::vector<ComplexMat<dim>>& B) {
  ComplexMat<dim> D;
  for (int i = 0; i < dim; ++i)
    for (int k = 0; k < dim; ++k) {
      std::complex<double> v = 0.0;
      for (std::size_t g = 0; g < A.size(); ++g)
        for (int J = 0; J < dim; ++J)
          for (int L = 0; L < dim; ++L)
            v += A[g](i * 3 + J, k * 3 + L) * B[g](J, L);
      D(i, k) = v;
    }
  if (B.size() == A.size() + 1) D += B.back(); // the stabilisation's sigma(k) I
  return D;
}

template int patch_cells_needed<1>(const DiscretisationSpec&, const Mat<1>&);
template int patch_cells_needed<2>(const DiscretisationSpec&, const Mat<2>&);
template int patch_cells_needed<3>(const DiscretisationSpec&, const Mat<3>&);
template std::vector<StiffnessBlock<1>> stiffness_blocks<1>(const DiscretisationSpec&,
                                                            const Material&, const Mat<1>&);
template std::vector<StiffnessBlock<2>> stiffness_blocks<2>(const DiscretisationSpec&,
                                                            const Material&, const Mat<2>&);
template std::vector<StiffnessBlock<3>> stiffness_blocks<3>(const DiscretisationSpec&,
                                                            const Material&, const Mat<3>&);
template std::vector<StiffnessBlock<1>> stiffness_blocks<1>(const InternalForce<1>&, const Mat<1>&);
template std::vector<StiffnessBlock<2>> stiffness_blocks<2>(const InternalForce<2>&, const Mat<2>&);
template std::vector<StiffnessBlock<3>> stiffness_blocks<3>(const InternalForce<3>&, const Mat<3>&);
template Vec<1> base_state_residual<1>(const DiscretisationSpec&, const Material&, const Mat<1>&);
template Vec<2> base_state_residual<2>(const DiscretisationSpec&, const Material&, const Mat<2>&);
template Vec<3> base_state_residual<3>(const DiscretisationSpec&, const Material&, const Mat<3>&);
template std::vector<CellPointState<1>> cell_point_states<1>(const DiscretisationSpec&,
                                                             const Material&, const Mat<1>&);
template std::vector<CellPointState<2>> cell_point_states<2>(const DiscretisationSpec&,
                                                             const Material&, const Mat<2>&);
template std::vector<CellPointState<3>> cell_point_states<3>(const DiscretisationSpec&,
                                                             const Material&, const Mat<3>&);
template ComplexMat<1> dispersion_matrix<1>(const std::vector<StiffnessBlock<1>>&, const Vec<1>&);
template ComplexMat<2> dispersion_matrix<2>(const std::vector<StiffnessBlock<2>>&, const Vec<2>&);
template ComplexMat<3> dispersion_matrix<3>(const std::vector<StiffnessBlock<3>>&, const Vec<3>&);
template class LagrangianSymbol<1>;
template class LagrangianSymbol<2>;
template class LagrangianSymbol<3>;

} // namespace mfstab
