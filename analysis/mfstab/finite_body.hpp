// Stability of finite particle models (free surfaces, irregular particle sets, cracks), where plane
// waves cannot look: the lowest eigenpairs of
//   K phi = omega^2 M phi,   K = d f_int / d x (exact, by AD of the force routine), M lumped,
// at a given state, with fixed unknowns removed. Verdicts as in the dispersion module: the expected
// rigid-body modes (dim translations for a periodic model; dim + dim(dim-1)/2 for a free body; none
// when unknowns are fixed) are counted and set aside; further zero modes are rank deficiency
// (neutral); negative or complex omega^2 are instabilities. A mode is zero when
// |omega^2| < zero_tolerance * omega0^2 with omega0^2 = mu0 / (rho0 h^2), the shear-wave frequency
// scale of the particle spacing.
//
// Eigenvalues: ARPACK in shift-invert mode on M^-1/2 K M^-1/2 (Lanczos for the symmetric Lagrangian
// kernel, Arnoldi for the Eulerian), the shifted matrix factorised once (CHOLMOD's supernodal
// Cholesky when it is positive definite, Eigen's SparseLU otherwise); the
// `modes` eigenvalues nearest the shift sigma = -shift_fraction * omega0^2 are returned.
#pragma once

#include "mfstab/internal_force.hpp"
#include "mfstab/sparse_tangent.hpp"
#include "mfstab/stability.hpp"

#include <Eigen/Sparse>

#include <array>
#include <complex>
#include <vector>

namespace mfstab {

struct ModesOptions {
  int modes = 10;
  double shift_fraction = 1e-3; // sigma = -shift_fraction * omega0^2
  double zero_tolerance = 1e-6; // on |omega^2| / omega0^2
  double imag_tolerance = 1e-6; // on |Im omega^2| / omega0^2
  /// automatic: dense LAPACK up to 400 unknowns, ARPACK above; dense: all eigenvalues by LAPACK;
  /// arpack: always ARPACK.
  enum class Solver { automatic, dense, arpack } solver = Solver::automatic;
  void validate() const;
};
constexpr std::array<EnumName<ModesOptions::Solver>, 3> names_of(ModesOptions::Solver) {
  using S = ModesOptions::Solver;
  return {{{S::automatic, "auto"}, {S::dense, "dense"}, {S::arpack, "arpack"}}};
}

struct Mode {
  std::complex<double> omega2; // rad^2/s^2
  Eigen::VectorXcd shape;      // displacement per unknown (fixed ones zero), unit norm
  std::string kind;            // rigid | zero-energy | elastic | unstable
};

template <int dim>
struct ModesResult {
  std::vector<Mode> modes; // ascending Re(omega^2)
  double omega0_sq = 0.0;  // mu0 / (rho0 h^2)
  int expected_rigid = 0, zero = 0, spurious_zero = 0, unstable = 0;
  Verdict verdict = Verdict::stable;
  int unknowns = 0;
  double assembly_seconds = 0.0, factor_seconds = 0.0, eigen_seconds = 0.0;
};

/// The lowest modes of `force`'s model at configuration c, with the unknowns flagged in `fixed`
/// (size particles x dim, may be empty) held. Throws DegenerateDiscretisation if the discretisation
/// breaks at c, InvalidInput for bad options.
template <int dim>
ModesResult<dim> lowest_modes(const InternalForce<dim>& force, const Configuration<dim>& c,
                              double density, const std::vector<char>& fixed,
                              const ModesOptions& options);

} // namespace mfstab
