#include "mfstab/finite_body.hpp"

#include <Eigen/Eigenvalues>

#include "mfstab/arpack_eigen.hpp"
#include "mfstab/eigenvalues.hpp"
#include "mfstab/tangent.hpp"
#include "mfstab/timing.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseLU>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace mfstab {

void ModesOptions::validate() const {
  if (modes < 1 || modes > 10000)
    throw InvalidInput("number of modes " + std::to_string(modes) + ": allowed 1 to 10000");
  if (!(shift_fraction > 0.0) || !(shift_fraction < 1.0))
    throw InvalidInput("shift fraction " + num(shift_fraction) + ": allowed (0, 1)");
  if (!(zero_tolerance > 0.0) || !(imag_tolerance > 0.0))
    throw InvalidInput("mode tolerances must be positive");
}

template <int dim>
ModesResult<dim> lowest_modes(const InternalForce<dim>& force, const Configuration<dim>& c,
                              double density, const std::vector<char>& fixed,
                              const ModesOptions& options) {
  options.validate();
  if (!(density > 0.0)) throw InvalidInput("density = " + num(density) + " kg/m^3: must be > 0");
  const ParticleModel<dim>& m = force.model();
  const int n = static_cast<int>(m.num_particles()) * dim;
  if (!fixed.empty() && static_cast<int>(fixed.size()) != n)
    throw InvalidInput("fixed-unknown mask of size " + std::to_string(fixed.size()) + " for " +
                       std::to_string(n) + " unknowns");
  ModesResult<dim> res;
  res.omega0_sq = shear_modulus(force.material()) / (density * m.spacing * m.spacing);
  bool any_fixed = false;
  std::vector<int> free_index(n, -1), free_dofs;
  for (int i = 0; i < n; ++i) {
    if (!fixed.empty() && fixed[i]) {
      any_fixed = true;
      continue;
    }
    free_index[i] = static_cast<int>(free_dofs.size());
    free_dofs.push_back(i);
  }
  const int nf = static_cast<int>(free_dofs.size());
  res.unknowns = nf;
  if (nf == 0)
    throw InvalidInput("no free unknowns: all " + std::to_string(n) +
                       " unknowns are held (every node is fixed, e.g. --fix boundary on a mesh "
                       "whose nodes all lie on its boundary): nothing can vibrate");
  if (any_fixed)
    res.expected_rigid = 0;
  else if (m.box.any_periodic())
    res.expected_rigid = dim;
  else
    res.expected_rigid = dim + dim * (dim - 1) / 2;

  auto t0 = std::chrono::steady_clock::now();
  const Eigen::SparseMatrix<double> K = assemble_tangent<dim>(force, c);
  res.assembly_seconds = seconds_since(t0);
  // A = M^-1/2 K M^-1/2 on the free unknowns (M diagonal, m = rho0 V0 per unknown)
  Eigen::VectorXd inv_sqrt_m(nf);
  for (int f = 0; f < nf; ++f)
    inv_sqrt_m(f) = 1.0 / std::sqrt(density * m.mass_volume[free_dofs[f] / dim]);
  std::vector<Eigen::Triplet<double>> ta;
  for (int col = 0; col < K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int fr = free_index[it.row()], fc = free_index[it.col()];
      if (fr >= 0 && fc >= 0) ta.emplace_back(fr, fc, inv_sqrt_m(fr) * it.value() * inv_sqrt_m(fc));
    }
  Eigen::SparseMatrix<double> A(nf, nf);
  A.setFromTriplets(ta.begin(), ta.end());
  const bool symmetric = force.settings().frame == KernelFrame::lagrangian;

  std::vector<std::complex<double>> lambda;
  Eigen::MatrixXcd vectors;
  const bool dense = options.solver == ModesOptions::Solver::dense ||
                     (options.solver == ModesOptions::Solver::automatic && nf <= 400);
  if (dense) {
    ComplexDynMat V;
    const Eigen::MatrixXd Ad(A);
    std::vector<std::complex<double>> all;
    if (symmetric) {
      // real symmetric: Eigen's solver (LAPACK's complex zheev crashed inside Debian 12's
      // OpenBLAS zgemv on this kind of machine, README Limits)
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Ad + Ad.transpose()));
      if (es.info() != Eigen::Success)
        throw DegenerateDiscretisation("the dense symmetric eigen-solve did not converge");
      for (Eigen::Index j = 0; j < es.eigenvalues().size(); ++j)
        all.emplace_back(es.eigenvalues()(j), 0.0);
      V = es.eigenvectors().cast<std::complex<double>>();
    } else {
      all = lapack_eigenvalues(ComplexDynMat(Ad.cast<std::complex<double>>()), false, &V);
    }
    std::vector<int> order(all.size());
    for (std::size_t j = 0; j < all.size(); ++j)
      order[j] = static_cast<int>(j);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return all[a].real() < all[b].real(); });
    const int keep = std::min<int>(options.modes, static_cast<int>(all.size()));
    vectors.resize(nf, keep);
    for (int j = 0; j < keep; ++j) {
      lambda.push_back(all[order[j]]);
      vectors.col(j) = V.col(order[j]).normalized();
    }
    res.eigen_seconds = seconds_since(t0) - res.assembly_seconds;
  } else {
    const double sigma = -options.shift_fraction * res.omega0_sq;
    t0 = std::chrono::steady_clock::now();
    Eigen::SparseMatrix<double> shifted = A;
    for (int f = 0; f < nf; ++f)
      shifted.coeffRef(f, f) -= sigma;
    shifted.makeCompressed();
    // symmetric and positive definite (a stable Lagrangian model, sigma < 0): CHOLMOD's supernodal
    // Cholesky; otherwise (indefinite, or the non-symmetric Eulerian tangent) sparse LU with COLAMD
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
    bool cholesky = false;
    llt.cholmod().print = 0; // an indefinite matrix falls back to LU, without CHOLMOD's warning
    if (symmetric) {
      llt.compute(shifted);
      cholesky = llt.info() == Eigen::Success;
    }
    if (!cholesky) {
      lu.compute(shifted);
      if (lu.info() != Eigen::Success)
        throw DegenerateDiscretisation("the shifted tangent K - sigma M is singular (sigma = " +
                                       num(sigma) + " rad^2/s^2): " + lu.lastErrorMessage());
    }
    res.factor_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    Eigen::VectorXd rhs(nf), sol(nf);
    const ArpackResult ar = arpack_shift_invert(
        nf, std::min(options.modes, nf - 2), sigma,
        [&](const double* x, double* y) {
          rhs = Eigen::Map<const Eigen::VectorXd>(x, nf);
          sol = cholesky ? Eigen::VectorXd(llt.solve(rhs)) : Eigen::VectorXd(lu.solve(rhs));
          Eigen::Map<Eigen::VectorXd>(y, nf) = sol;
        },
        symmetric);
    res.eigen_seconds = seconds_since(t0);
    lambda = ar.lambda;
    vectors = ar.vectors;
  }
  // back to displacements phi = M^-1/2 psi, on all unknowns
  std::vector<int> order(lambda.size());
  for (std::size_t j = 0; j < lambda.size(); ++j)
    order[j] = static_cast<int>(j);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return lambda[a].real() < lambda[b].real(); });
  int rigid_left = res.expected_rigid;
  for (int j : order) {
    Mode md;
    md.omega2 = lambda[j];
    md.shape = Eigen::VectorXcd::Zero(n);
    for (int f = 0; f < nf; ++f)
      md.shape(free_dofs[f]) = inv_sqrt_m(f) * vectors(f, j);
    md.shape.normalize();
    const double re = md.omega2.real() / res.omega0_sq,
                 im = std::abs(md.omega2.imag()) / res.omega0_sq;
    if (re < -options.zero_tolerance || im > options.imag_tolerance) {
      md.kind = "unstable";
      ++res.unstable;
    } else if (std::abs(re) < options.zero_tolerance) {
      ++res.zero;
      if (rigid_left > 0)
        md.kind = "rigid", --rigid_left;
      else
        md.kind = "zero-energy", ++res.spurious_zero;
    } else {
      md.kind = "elastic";
    }
    res.modes.push_back(std::move(md));
  }
  res.verdict = res.unstable > 0        ? Verdict::unstable
                : res.spurious_zero > 0 ? Verdict::neutral
                                        : Verdict::stable;
  return res;
}

template ModesResult<1> lowest_modes<1>(const InternalForce<1>&, const Configuration<1>&, double,
                                        const std::vector<char>&, const ModesOptions&);
template ModesResult<2> lowest_modes<2>(const InternalForce<2>&, const Configuration<2>&, double,
                                        const std::vector<char>&, const ModesOptions&);
template ModesResult<3> lowest_modes<3>(const InternalForce<3>&, const Configuration<3>&, double,
                                        const std::vector<char>&, const ModesOptions&);

} // namespace mfstab
