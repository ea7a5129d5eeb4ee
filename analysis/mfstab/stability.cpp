#include "mfstab/stability.hpp"

#include "mfstab/eigenvalues.hpp"
#include "mfstab/growth_rate.hpp"

#include <array>
#include <cmath>

namespace mfstab {

Mat<2> plane_state(double lambda1, double lambda2, double gamma, double theta) {
  for (const auto& [name, v] : {std::pair<const char*, double>{"lambda1", lambda1},
                                {"lambda2", lambda2},
                                {"gamma", gamma},
                                {"theta", theta}})
    if (!std::isfinite(v)) throw InvalidInput(std::string(name) + " = " + num(v) + ": not finite");
  if (!(lambda1 > 0.0) || !(lambda2 > 0.0))
    throw InvalidInput("stretches (" + num(lambda1) + ", " + num(lambda2) + "): must be positive");
  Mat<2> U;
  U << lambda1, gamma, 0.0, lambda2;
  if (theta == 0.0) return U;
  Mat<2> R;
  R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return R * U * R.transpose();
}

void StabilityOptions::validate() const {
  if (k_samples < 2 || k_samples > 4096)
    throw InvalidInput("k samples per half axis = " + std::to_string(k_samples) +
                       ": allowed 2 to 4096");
  if (!(zero_tolerance > 0.0) || !(zero_tolerance < 1.0))
    throw InvalidInput("zero tolerance = " + num(zero_tolerance) + ": allowed (0, 1)");
  if (!(imag_tolerance > 0.0) || !(imag_tolerance < 1.0))
    throw InvalidInput("imaginary tolerance = " + num(imag_tolerance) + ": allowed (0, 1)");
}

template <int dim>
StateAnalyser<dim>::StateAnalyser(DiscretisationSpec spec, Material material,
                                  StabilityOptions options)
    : spec_(std::move(spec)), material_(std::move(material)), options_(options) {
  spec_.validate();
  if (spec_.dim != dim)
    throw InvalidInput("discretisation of dimension " + std::to_string(spec_.dim) + " given to a " +
                       std::to_string(dim) + "D analyser");
  options_.validate();
  mass_ = particle_mass(spec_);
  mu0_ = shear_modulus(material_);
  V0_ = std::pow(spec_.spacing, dim);
  const int n = options_.k_samples;
  const double dk = std::acos(-1.0) / spec_.spacing / n;
  if constexpr (dim == 1) {
    for (int i = 1; i <= n; ++i)
      k_.push_back(Vec<1>(i * dk));
  } else if constexpr (dim == 2) {
    for (int j = 0; j <= n; ++j)
      for (int i = -n + 1; i <= n; ++i) {
        if (i == 0 && j == 0) continue;
        if (j == 0 && i < 0) continue; // k and -k give the same eigenvalues
        if (j == n && i < 0) continue; // k2 = pi/h is the same line as k2 = -pi/h
        k_.push_back(Vec<2>(i * dk, j * dk));
      }
  } else {
    // the half k3 >= 0; on the plane k3 = 0 the half (k2, k1) > 0 lexicographically
    for (int l = 0; l <= n; ++l)
      for (int j = -n + 1; j <= n; ++j)
        for (int i = -n + 1; i <= n; ++i) {
          if (l == 0 && (j < 0 || (j == 0 && i <= 0))) continue;
          k_.push_back(Vec<3>(i * dk, j * dk, l * dk));
        }
  }
  // Mirror test on one cell of the patch for each axis a < dim - 1: every quadrature point
  // (offset, volume) has its image under X_a -> -X_a, modulo the lattice.
  std::array<bool, 3> mirror_axis{false, false, false};
  if constexpr (dim >= 2) {
    const ParticleModel<dim> cell = periodic_patch<dim>(spec_, 3);
    for (int axis = 0; axis < dim - 1; ++axis) {
      mirror_axis[axis] = true;
      for (const auto& a : cell.quadrature) {
        bool found = false;
        for (const auto& b : cell.quadrature) {
          Vec<dim> d = a.X;
          d(axis) = -d(axis);
          d -= b.X;
          for (int c = 0; c < dim; ++c)
            d(c) -= spec_.spacing * std::round(d(c) / spec_.spacing);
          if (d.norm() < 1e-9 * spec_.spacing && std::abs(a.volume - b.volume) <= 1e-12 * a.volume)
            found = true;
        }
        mirror_axis[axis] = mirror_axis[axis] && found;
      }
    }
  }
  mirror_ = dim >= 2;
  for (int axis = 0; axis < dim - 1; ++axis)
    mirror_ = mirror_ && mirror_axis[axis];
  for (std::size_t m = 0; m < k_.size(); ++m) {
    bool reduced = true;
    for (int axis = 0; axis < dim - 1; ++axis)
      reduced = reduced && k_[m](axis) >= 0.0;
    if (reduced) quarter_.push_back(m);
  }
  if (closed_form()) {
    symbol_.emplace(spec_, material_);
    moment_.reserve(k_.size());
    for (const Vec<dim>& k : k_)
      moment_.push_back(symbol_->moments(k));
  }
}

template <int dim>
bool StateAnalyser<dim>::closed_form() const {
  // Precondition of LagrangianSymbol: kernel fixed in the reference frame and a hyperelastic
  // material (every Material is); valid for every gradient, quadrature and arrangement. The
  // pairwise hourglass penalties (pair_penalty.hpp) are not in it: the AD path then.
  return options_.fast_path && spec_.kernel.frame == KernelFrame::lagrangian &&
         !spec_.kernel.pair_penalty.active();
}

template <int dim>
std::shared_ptr<const InternalForce<dim>> StateAnalyser<dim>::patch(const Mat<dim>& F) const {
  const int cells = patch_cells_needed<dim>(spec_, F);
  {
    const std::lock_guard<std::mutex> lock(patches_->mutex);
    const auto it = patches_->patches.find(cells);
    if (it != patches_->patches.end()) return it->second;
  }
  // built outside the lock (another thread may build the same one: the first stored wins)
  auto built = std::make_shared<const InternalForce<dim>>(periodic_patch<dim>(spec_, cells),
                                                          spec_.kernel, material_);
  const std::lock_guard<std::mutex> lock(patches_->mutex);
  return patches_->patches.emplace(cells, std::move(built)).first->second;
}

template <int dim>
std::vector<StiffnessBlock<dim>> StateAnalyser<dim>::blocks(const Mat<dim>& F) const {
  if (!(F.determinant() > 0.0))
    throw DegenerateDiscretisation("det F = " + num(F.determinant()) + ": must be positive");
  return stiffness_blocks<dim>(*patch(F), F);
}

template <int dim>
ComplexMat<dim> StateAnalyser<dim>::matrix(const Mat<dim>& F, const Vec<dim>& k) const {
  if (closed_form()) return symbol_->matrix(symbol_->tangents(material_, F), k);
  return dispersion_matrix<dim>(this->blocks(F), k);
}

namespace {

template <int dim>
struct Probe {
  double r = 0.0;      // min Re(mu)/s
  double i = 0.0;      // max |Im(mu)|/s
  double growth = 0.0; // max Im(omega), 1/s
  double omega2 = 0.0; // min Re(mu)/m
  double max_abs_omega2 = 0.0;
  std::complex<double> critical_mu;
};

} // namespace

template <int dim>
StateResult<dim> StateAnalyser<dim>::analyse(const Mat<dim>& F) const {
  return analyse(F, material_);
}

template <int dim>
StateResult<dim> StateAnalyser<dim>::analyse(const Mat<dim>& F, const Material& material) const {
  if (&material != &material_ && !(closed_form() && shear_modulus(material) == mu0_))
    return StateAnalyser<dim>(spec_, material, options_).analyse(F);
  StateResult<dim> res;
  const bool hermitian = spec_.kernel.frame == KernelFrame::lagrangian;
  std::vector<StiffnessBlock<dim>> blocks;
  std::vector<Tensor4<3>> A;
  try {
    if (closed_form())
      A = symbol_->tangents(material, F);
    else
      blocks = this->blocks(F);
  } catch (const DegenerateDiscretisation& e) {
    res.verdict = Verdict::degenerate;
    res.reason = e.what();
    res.min_omega2 = res.min_normalised = std::nan("");
    return res;
  }
  auto D_at = [&](const Vec<dim>& k, const std::vector<ComplexMat<dim>>* B) {
    if (closed_form()) return B ? LagrangianSymbol<dim>::matrix(A, *B) : symbol_->matrix(A, k);
    return dispersion_matrix<dim>(blocks, k);
  };
  auto probe = [&](const Vec<dim>& k, const std::vector<ComplexMat<dim>>* B) {
    const ComplexMat<dim> D = D_at(k, B);
    std::array<std::complex<double>, dim> mu;
    if (options_.fast_path) {
      mu = small_eigenvalues<dim>(D, hermitian);
    } else {
      const std::vector<std::complex<double>> m = lapack_eigenvalues(D, hermitian);
      for (int a = 0; a < dim; ++a)
        mu[a] = m[a];
    }
    const double s = mu0_ * V0_ * k.squaredNorm();
    Probe<dim> p;
    p.r = 1e300;
    double max_abs = 0.0; // |mu|, its square root taken once
    for (const std::complex<double>& m : mu) {
      const double r = m.real() / s;
      if (r < p.r) p.r = r, p.critical_mu = m;
      p.i = std::max(p.i, std::abs(m.imag()) / s);
      const double a = m.imag() == 0.0 ? std::abs(m.real()) : std::abs(m);
      max_abs = std::max(max_abs, a);
      p.growth = std::max(p.growth, growth_rate(m, mass_));
    }
    p.omega2 = p.critical_mu.real() / mass_;
    p.max_abs_omega2 = max_abs / mass_; // the square root is taken once, for the result
    return p;
  };
  auto is_unstable = [&](const Probe<dim>& p) {
    return p.r < -options_.zero_tolerance || p.i > options_.imag_tolerance;
  };

  bool unstable = false;
  double best_r = 1e300, best_g = -1.0;
  std::size_t arg_r = 0, arg_g = 0;
  res.min_omega2 = 1e300;
  // the reduced zone needs F to commute with every mirror: F diagonal
  bool diagonal = true;
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b)
      diagonal = diagonal && (a == b || F(a, b) == 0.0);
  const bool quarter = options_.use_symmetry && mirror_ && diagonal;
  const std::size_t count = quarter ? quarter_.size() : k_.size();
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t n = quarter ? quarter_[c] : c;
    const Probe<dim> p = probe(k_[n], closed_form() ? &moment_[n] : nullptr);
    if (is_unstable(p)) {
      unstable = true;
      if (p.growth > best_g) best_g = p.growth, arg_g = n;
    }
    if (p.r < best_r) best_r = p.r, arg_r = n;
    res.min_omega2 = std::min(res.min_omega2, p.omega2);
    res.max_omega = std::max(res.max_omega, p.max_abs_omega2);
  }
  res.max_omega = std::sqrt(res.max_omega);

  // Compass-search refinement of the deciding quantity: -growth (unstable) or r (otherwise).
  Vec<dim> k_best = unstable ? k_[arg_g] : k_[arg_r];
  auto objective = [&](const Vec<dim>& k) {
    if (k.squaredNorm() == 0.0) return std::make_pair(1e300, Probe<dim>{});
    const Probe<dim> p = probe(k, nullptr);
    return std::make_pair(unstable ? -p.growth : p.r, p);
  };
  auto [f_best, p_best] = objective(k_best);
  if (options_.refine && (unstable || best_r < options_.refine_margin)) {
    const double kmax = std::acos(-1.0) / spec_.spacing;
    double step = kmax / options_.k_samples;
    const double step_min = 1e-2 * step;
    int evaluations = 0;
    while (step > step_min && evaluations < 400) {
      bool moved = false;
      for (int a = 0; a < dim && !moved; ++a)
        for (double sign : {1.0, -1.0}) {
          Vec<dim> k = k_best;
          k(a) += sign * step;
          if (std::abs(k(a)) > kmax) continue; // stay inside the zone
          auto [f, p] = objective(k);
          ++evaluations;
          if (f < f_best) {
            f_best = f, p_best = p, k_best = k, moved = true;
            break;
          }
        }
      if (!moved) step *= 0.5;
    }
    if (!unstable && is_unstable(p_best)) unstable = true; // refinement crossed the threshold
  }
  res.min_normalised = unstable ? std::min(best_r, p_best.r) : std::min(best_r, f_best);
  res.min_omega2 = std::min(res.min_omega2, p_best.omega2);
  res.k_critical = k_best;
  // Polarisation: eigenvector of the deciding eigenvalue at the critical k.
  const ComplexMat<dim> Dc = D_at(k_best, nullptr);
  const std::array<std::complex<double>, dim> mu = small_eigenvalues<dim>(Dc, hermitian);
  std::size_t pick = 0;
  for (std::size_t a = 1; a < mu.size(); ++a) {
    const auto growth = [&](std::complex<double> m) { return std::abs(m) - m.real(); };
    if (unstable ? growth(mu[a]) > growth(mu[pick]) : mu[a].real() < mu[pick].real()) pick = a;
  }
  res.polarisation = small_eigenvector<dim>(Dc, mu[pick]);
  if (unstable) {
    res.verdict = Verdict::unstable;
    res.growth_rate = std::max(best_g, p_best.growth);
  } else if (res.min_normalised < options_.zero_tolerance) {
    res.verdict = Verdict::neutral;
  } else {
    res.verdict = Verdict::stable;
  }
  return res;
}

template <int dim>
StateResult<dim> exact_state(const Material& material, double density, const Mat<dim>& F,
                             double zero_tolerance) {
  if (!(F.determinant() > 0.0))
    throw InvalidInput("deformation gradient with det F = " + num(F.determinant()) +
                       ": must be positive");
  const AcousticMinimum<dim> am =
      minimum_acoustic_eigenvalue<dim>(tangent_moduli(material, embed_in_3d<dim, double>(F), dim));
  StateResult<dim> res;
  const double mu0 = shear_modulus(material);
  res.min_normalised = am.min_eigenvalue / mu0;
  res.min_omega2 = am.min_eigenvalue / density;
  res.k_critical = am.direction;
  res.polarisation = am.polarisation.template cast<std::complex<double>>();
  if (res.min_normalised < -zero_tolerance) {
    res.verdict = Verdict::unstable;
    res.growth_rate = std::sqrt(-am.min_eigenvalue / density);
  } else if (res.min_normalised < zero_tolerance) {
    res.verdict = Verdict::neutral;
  }
  return res;
}

template StateResult<1> exact_state<1>(const Material&, double, const Mat<1>&, double);
template StateResult<2> exact_state<2>(const Material&, double, const Mat<2>&, double);
template StateResult<3> exact_state<3>(const Material&, double, const Mat<3>&, double);
template class StateAnalyser<1>;
template class StateAnalyser<2>;
template class StateAnalyser<3>;

} // namespace mfstab
