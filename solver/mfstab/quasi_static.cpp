#include "mfstab/quasi_static.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseLU>

#include <cmath>

namespace mfstab {

void NewtonOptions::validate() const {
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw InvalidInput("Newton tolerance = " + num(tolerance) + ": allowed (0, 1)");
  if (!(force_scale > 0.0 && std::isfinite(force_scale)))
    throw InvalidInput("Newton force scale = " + num(force_scale) + ": must be > 0");
  if (max_iterations < 1 || max_iterations > 1000)
    throw InvalidInput("Newton iterations = " + std::to_string(max_iterations) +
                       ": allowed 1 to 1000");
  if (max_halvings < 0 || max_halvings > 60)
    throw InvalidInput("Newton halvings = " + std::to_string(max_halvings) + ": allowed 0 to 60");
}

template <int dim>
double stored_energy(const InternalForce<dim>& force, const Configuration<dim>& c) {
  std::vector<Vec<dim>> f;
  std::vector<Mat<dim>> F;
  force.assemble(c, f, &F);
  double E = 0.0;
  const auto& qps = force.model().quadrature;
  for (std::size_t q = 0; q < qps.size(); ++q)
    E += qps[q].volume * strain_energy(force.material(), embed_in_3d<dim, double>(F[q]));
  return E + force.stabilisation_energy(c); // W_s (zero for alpha = 0): part of the potential
}

namespace {

// |f_int| over the free unknowns, or NaN where a quadrature point inverts.
template <int dim>
double free_residual(const InternalForce<dim>& force, const Configuration<dim>& c,
                     const std::vector<char>& fixed, Eigen::VectorXd* r) {
  std::vector<Vec<dim>> f;
  try {
    force.assemble(c, f);
  } catch (const DegenerateDiscretisation&) {
    return std::nan("");
  }
  double s = 0.0;
  if (r) r->setZero(Eigen::Index(f.size()) * dim);
  for (std::size_t I = 0; I < f.size(); ++I)
    for (int a = 0; a < dim; ++a)
      if (!fixed[I * dim + a]) {
        s += f[I](a) * f[I](a);
        if (r) (*r)(Eigen::Index(I) * dim + a) = f[I](a);
      }
  return std::sqrt(s);
}

} // namespace

template <int dim>
struct NewtonSolver<dim>::Factorisation {
  // a tangent that is not positive definite falls back to LU; CHOLMOD would print a warning on
  // stderr for it (print level 0: the library stays silent)
  Factorisation() { llt.cholmod().print = 0; }
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
  bool analysed = false;
};

template <int dim>
NewtonSolver<dim>::~NewtonSolver() = default;
template <int dim>
NewtonSolver<dim>::NewtonSolver(NewtonSolver&&) noexcept = default;

template <int dim>
NewtonSolver<dim>::NewtonSolver(const InternalForce<dim>& force, std::vector<char> fixed,
                                NewtonOptions options)
    : force_(&force), fixed_(std::move(fixed)), options_(options),
      factorisation_(std::make_unique<Factorisation>()) {
  options_.validate();
  const std::size_t n = force.model().num_particles() * dim;
  if (fixed_.size() != n)
    throw InvalidInput("fixed flags: " + std::to_string(fixed_.size()) + " for " +
                       std::to_string(n) + " unknowns");
  slot_.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    if (!fixed_[i]) slot_[i] = int(free_.size()), free_.push_back(int(i));
  if (options_.closed_form_tangent && has_closed_form_tangent<dim>(force))
    closed_form_.emplace(force, slot_);
}

template <int dim>
Eigen::SparseMatrix<double> NewtonSolver<dim>::free_tangent(const Configuration<dim>& c) {
  if (closed_form_) return closed_form_->assemble(c);
  // K_ff from the AD tangent (row I*dim+a, column J*dim+b)
  const Eigen::SparseMatrix<double> K = assemble_tangent<dim>(*force_, c);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(K.nonZeros());
  for (int k = 0; k < K.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, k); it; ++it)
      if (slot_[it.row()] >= 0 && slot_[it.col()] >= 0)
        t.emplace_back(slot_[it.row()], slot_[it.col()], it.value());
  const int nf = int(free_.size());
  Eigen::SparseMatrix<double> Kff(nf, nf);
  Kff.setFromTriplets(t.begin(), t.end());
  return Kff;
}

template <int dim>
NewtonResult NewtonSolver<dim>::solve(Configuration<dim>& c) {
  const InternalForce<dim>& force = *force_;
  const std::vector<char>& fixed = fixed_;
  const int nf = int(free_.size());
  NewtonResult res;
  Eigen::VectorXd r;
  double norm = free_residual<dim>(force, c, fixed, &r);
  if (!std::isfinite(norm))
    throw DegenerateDiscretisation("quasi-static start: a quadrature point is inverted (det F <= "
                                   "0) or the force is not finite");
  res.residuals.push_back(norm);
  const double target = options_.tolerance * options_.force_scale;
  while (norm > target && res.iterations < options_.max_iterations) {
    const Eigen::SparseMatrix<double> Kff = free_tangent(c);
    Eigen::VectorXd rf(nf);
    for (int i = 0; i < nf; ++i)
      rf(i) = r(free_[i]);
    Eigen::VectorXd dx;
    // the pattern is the same at every iteration (closed form) or nearly so (AD: exact zeros
    // may drop), so the symbolic analysis is kept only for the closed form
    auto& llt = factorisation_->llt;
    if (!factorisation_->analysed || !closed_form_)
      llt.analyzePattern(Kff), factorisation_->analysed = true;
    llt.factorize(Kff);
    const bool ok = llt.info() == Eigen::Success;
    if (ok) dx = llt.solve(-rf);
    if (!ok) {
      Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
      lu.compute(Kff);
      if (lu.info() != Eigen::Success)
        throw DegenerateDiscretisation("quasi-static Newton iteration " +
                                       std::to_string(res.iterations + 1) +
                                       ": the tangent on the free unknowns is singular");
      dx = lu.solve(-rf);
      res.used_lu = true;
    }
    const std::vector<Vec<dim>> x0 = c.x;
    double alpha = 1.0, trial = std::nan("");
    Eigen::VectorXd r_trial;
    for (int h = 0; h <= options_.max_halvings; ++h, alpha *= 0.5) {
      for (int i = 0; i < nf; ++i)
        c.x[free_[i] / dim](free_[i] % dim) = x0[free_[i] / dim](free_[i] % dim) + alpha * dx(i);
      trial = free_residual<dim>(force, c, fixed, &r_trial);
      // the full step is kept whenever it lowers the residual (always, near the solution:
      // quadratic convergence); otherwise it is halved
      if (std::isfinite(trial) && (trial < norm || h == options_.max_halvings)) break;
    }
    if (!std::isfinite(trial)) {
      c.x = x0;
      throw DegenerateDiscretisation("quasi-static Newton iteration " +
                                     std::to_string(res.iterations + 1) +
                                     ": every step length inverts a quadrature point (det F <= 0)");
    }
    ++res.iterations;
    norm = trial;
    r = r_trial;
    res.residuals.push_back(norm);
  }
  res.converged = norm <= target;
  return res;
}

template <int dim>
NewtonResult newton_equilibrium(const InternalForce<dim>& force, Configuration<dim>& c,
                                const std::vector<char>& fixed, const NewtonOptions& options) {
  NewtonSolver<dim> solver(force, fixed, options);
  return solver.solve(c);
}

template class NewtonSolver<2>;
template class NewtonSolver<3>;
template double stored_energy<2>(const InternalForce<2>&, const Configuration<2>&);
template double stored_energy<3>(const InternalForce<3>&, const Configuration<3>&);
template NewtonResult newton_equilibrium<2>(const InternalForce<2>&, Configuration<2>&,
                                            const std::vector<char>&, const NewtonOptions&);
template NewtonResult newton_equilibrium<3>(const InternalForce<3>&, Configuration<3>&,
                                            const std::vector<char>&, const NewtonOptions&);

} // namespace mfstab
