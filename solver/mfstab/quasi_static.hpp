// Quasi-static equilibrium of a particle model: the stored energy E(x) = sum_q V_q psi(F_q)
// (paper eq. 8's quadrature of the strain energy; its gradient is f_int) is made stationary on the
// free unknowns by Newton's method on the exact sparse tangent K = d f_int / d x
// (sparse_tangent.hpp):
//   K_ff dx_f = -f_int,f(x),   x_f += alpha dx_f,
// K_ff factorised by CHOLMOD's supernodal Cholesky (Eigen's SparseLU where it is not positive
// definite), alpha = 1, halved while the step would invert a quadrature point (det F <= 0) or raise the
// residual norm |f_int,f|; the prescribed unknowns keep their values. Converged when
// |f_int,f| <= tolerance * force_scale (N per m^(3-dim)).
//
// Example:
//   NewtonOptions opt;  opt.force_scale = mu * h;
//   NewtonResult r = newton_equilibrium<2>(force, c, fixed, opt);   // c.x updated in place
//   double E = stored_energy<2>(force, c);
#pragma once

#include "mfstab/internal_force.hpp"
#include "mfstab/sparse_tangent.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace mfstab {

struct NewtonOptions {
  double tolerance = 1e-10; // on |f_int,f| / force_scale
  double force_scale = 1.0; // N per m^(3-dim): e.g. mu h (a stress times a spacing)
  int max_iterations = 30;  // Newton iterations per solve
  int max_halvings = 30;    // step halvings per iteration
  /// The closed-form Lagrangian tangent where it applies (sparse_tangent.hpp), else the AD one.
  bool closed_form_tangent = true;
  void validate() const; // throws InvalidInput naming the value
};

struct NewtonResult {
  std::vector<double> residuals; // |f_int,f| before each iteration and after the last
  int iterations = 0;
  bool converged = false;
  bool used_lu = false; // the tangent was not positive definite (Cholesky failed): LU was used
};

/// E = sum_q V_q psi(F_q) + W_s (the non-affine stabilisation, stabilisation.hpp) (J per
/// m^(3-dim)); hyperelastic materials only. Its gradient is the internal force.
template <int dim>
double stored_energy(const InternalForce<dim>& force, const Configuration<dim>& c);

/// Newton's method on one model with fixed prescribed unknowns, reused over load steps: the
/// tangent's pattern (closed form) and the Cholesky's symbolic analysis are made once.
template <int dim>
class NewtonSolver {
public:
  NewtonSolver(const InternalForce<dim>& force, std::vector<char> fixed, NewtonOptions options);
  /// From c (updated in place) to equilibrium; see newton_equilibrium.
  NewtonResult solve(Configuration<dim>& c);
  ~NewtonSolver();
  NewtonSolver(NewtonSolver&&) noexcept;

private:
  const InternalForce<dim>* force_;
  std::vector<char> fixed_;
  NewtonOptions options_;
  std::vector<int> slot_, free_;
  std::optional<LagrangianTangent<dim>> closed_form_;
  struct Factorisation; // CHOLMOD, kept out of this header
  std::unique_ptr<Factorisation> factorisation_;
  Eigen::SparseMatrix<double> free_tangent(const Configuration<dim>& c);
};

/// Newton's method from c (updated in place); `fixed` flags prescribed unknowns (I*dim+a), size
/// particles*dim. Throws DegenerateDiscretisation naming the iteration when no halving of a step
/// keeps every quadrature point uninverted.
template <int dim>
NewtonResult newton_equilibrium(const InternalForce<dim>& force, Configuration<dim>& c,
                                const std::vector<char>& fixed, const NewtonOptions& options);

} // namespace mfstab
