// Pairwise hourglass penalties of total-Lagrangian SPH, inside the one internal force (beside the
// non-affine stabilisation of stabilisation.hpp, which stays as it is). One implementation for
// three published forms; each is a longitudinal pair spring on the error of the average
// deformation gradient along the bond.
//
// Notation: particle i is a (nodal) quadrature point, j a neighbour of its reference stencil,
// X_ij = X_j - X_i, R = |X_ij|, x_ij = x_j - x_i, r = |x_ij|, F_i the corrected deformation gradient
// of eq. 15 at i, V the reference volumes (m^dim), W the normalised kernel W(R) =
// p(R/R0)/(c_d R0^d) (1/m^d; c_d = weight_integral, R0 the support radius), W' = dW/dR.
//
// Ganzenmueller, CMAME 286 (2015) 87, eqs. 17-24 (`ganzenmueller`, amplitude alpha):
//   eps^i_ij = F_i X_ij - x_ij,  delta^i_ij = eps^i_ij . x_ij / r,
//   f_i = -1/2 alpha sum_j (V_i V_j W(R) E / R^2) (delta^i_ij + delta^j_ji) x_ij / r     (N),
// a force on i (added to m a_i); E Young's modulus (Pa). delta^j_ji = (F_j X_ij - x_ij) . x_ij / r,
// so delta^i + delta^j = 2 gamma . x_ij / r with gamma = 1/2 (F_i + F_j) X_ij - x_ij.
//
// LAMMPS `pair smd/tlsph` (src/MACHDYN/pair_smd_tlsph.cpp, PairTlsph::ComputeForces, elastic
// branch; `lammps`, amplitude hg), with h = R0 the support radius:
//   g = gamma . x_ij clamped to |g| <= 0.1 r,  delta = 1/2 g / (r + 0.1 h),
//   f_i = -hg delta V_i V_j W(R) E / (R^2 + 0.01 h^2) x_ij / (r + 0.01 h).
// Mapping. Both are linear in gamma at small amplitude; at r = R (gamma . x_ij = r gamma . x^_ij)
//   LAMMPS:  f_i = -(hg/2) [r^2 R^2 / ((r + 0.1h)(r + 0.01h)(R^2 + 0.01h^2))] V V W E/R^2 gamma.x^ x^
//   paper:   f_i = -alpha V V W E / R^2 gamma . x^ x^,
// so alpha_paper = hg reg / 2, reg = R^4 / ((R + 0.1h)(R + 0.01h)(R^2 + 0.01h^2)) per bond (at
// h = 2.01 dx, nearest neighbours: reg = 0.785, alpha = 0.39 hg); reg -> 1 as the shifts vanish
// (tests/core/test_pair_penalty.cpp checks both). The clamp is unit-dependent in LAMMPS (it
// compares m^2 to m; mfstab works in metres): for dx = 1 mm it never acts.
//
// SPHinXsys GNOG, generalised non-hourglass (Zhang et al., arXiv:2409.11474; SPHinXsys
// src/shared/particle_dynamics/continuum_dynamics/continuum_integration.cpp,
// ShearStressRelaxationHourglassControl1stHalf, xi = 2.0; `sphinxsys`, amplitude xi): updated
// Lagrangian there, the penalty on the velocity mismatch integrated in time. Its total-Lagrangian
// displacement form here: the integral of v_i - v_j - 1/2 (L_i + L_j)(x_i - x_j) is -gamma, so
//   f_i = -xi sum_j (V_i V_j G |W'(R)| / R) 1/2 (delta^i_ij + delta^j_ji) x_ij / r,
// the paper form with alpha E W/R^2 replaced by xi G |W'|/R (G the shear modulus). Differences:
// the weight is taken at the reference R (SPHinXsys: current r), and no rotation of the
// accumulated acceleration (there is none to rotate in the displacement form).
//
// Quadrature. The three are pair terms between particles with a deformation gradient each, as in
// TLSPH's nodal integration. mfstab takes them with nodal integration only (every quadrature point
// a particle), the Lagrangian kernel and corrected gradients (F_i X_ij reproduces affine fields
// exactly: the force vanishes for every x = A X + b and is objective); anything else is refused
// (InternalForce, KernelSettings::validate). The pair force splits exactly into two halves, each
// depending on one particle's F only: point i adds, for each neighbour j,
//   h_ij = 1/2 c_ij a_i x_ij / (d_1 d_2),  a_i = eps^i_ij . x_ij,
// to f_int,i and -h_ij to f_int,j (f_int = -f above; paper and GNOG: d_1 = d_2 = r; LAMMPS:
// d_1 = r + 0.1 h, d_2 = r + 0.01 h), with c_ij = alpha V_i V_j W E / R^2, (hg/2) V_i V_j W E /
// (R^2 + 0.01 h^2), xi V_i V_j G |W'| / R. Point j adds h_ji, which acts on i as -h_ji, and
// a_j = eps^j_ji . x_ji = (F_j X_ij - x_ij) . x_ij, so i receives 1/2 c (a_i + a_j) x_ij/(d_1 d_2):
// the pair force, momentum conserved. So the term lives in the per-point contribution that the
// solver integrates and the analysis differentiates. Where this differs from LAMMPS: the clamp
// acts on each half (|a_i| <= 0.1 r), LAMMPS's on the sum; identical whenever neither half
// reaches it (always in the linearisation about a homogeneous state, where a = 0). The term has
// no energy (the pair forces are not a gradient for varying F); it is checked against central
// differences instead.
#pragma once

#include "mfstab/enum_names.hpp"
#include "mfstab/types.hpp"
#include "mfstab/weight_function.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace mfstab {

enum class PairPenaltyKind { none, ganzenmueller, lammps, sphinxsys };
constexpr std::array<EnumName<PairPenaltyKind>, 4> names_of(PairPenaltyKind) {
  return {{{PairPenaltyKind::none, "none"},
           {PairPenaltyKind::ganzenmueller, "ganzenmueller"},
           {PairPenaltyKind::lammps, "lammps"},
           {PairPenaltyKind::sphinxsys, "sphinxsys"}}};
}

struct PairPenaltySettings {
  PairPenaltyKind kind = PairPenaltyKind::none;
  /// Dimensionless: alpha (ganzenmueller), hg (lammps), xi (sphinxsys); >= 0, 0 = off.
  double amplitude = 0.0;
  bool active() const { return kind != PairPenaltyKind::none && amplitude > 0.0; }
  /// InvalidInput naming the amplitude unless it is finite and in [0, 1000].
  void validate() const {
    if (!(amplitude >= 0.0) || !(amplitude <= 1000.0))
      throw InvalidInput("pair penalty (" + std::string(to_string(kind)) +
                         ") amplitude = " + num(amplitude) + ": allowed 0 to 1000 (0 = off)");
  }
};

/// The regularising lengths of one form (m): d_1 = r + shift_1, d_2 = r + shift_2, and whether
/// a_i is clamped to 0.1 r. Zero shifts and no clamp: the paper's form.
struct PairPenaltyShape {
  double shift_1 = 0.0, shift_2 = 0.0;
  bool clamp = false;
  /// LAMMPS's for the support radius h (m): 0.1 h, 0.01 h, clamped.
  static PairPenaltyShape lammps(double h) { return {0.1 * h, 0.01 * h, true}; }
};

/// The half force h_ij of point i on its neighbour j (see above; N per m^(3-dim)), for
/// eps = F_i X_ij - x_ij and x_ij, with the pair constant c_ij.
template <int dim, class S>
Vec<dim, S> pair_penalty_half(double c, const PairPenaltyShape& shape, const Vec<dim, S>& eps,
                              const Vec<dim, S>& xij) {
  using std::sqrt;
  const S r = sqrt(xij.squaredNorm());
  S a = eps.dot(xij); // m^2
  if (shape.clamp) {  // |a| <= 0.1 r, as LAMMPS (metres)
    const S limit = S(0.1) * r;
    if (value_of(a) > value_of(limit)) a = limit;
    if (value_of(a) < -value_of(limit)) a = -limit;
  }
  return xij * (S(0.5 * c) * a / ((r + S(shape.shift_1)) * (r + S(shape.shift_2))));
}

template <int dim>
class PairPenalty {
public:
  PairPenalty() = default;
  /// E, G (Pa), the weight and support radius R0 (m) of the kernel; per quadrature point its
  /// volume and particle, the particles' volumes, and the reference stencils.
  template <class Stencil>
  PairPenalty(const PairPenaltySettings& s, double youngs_modulus, double shear_modulus,
              WeightKind weight, double support_radius, const std::vector<double>& point_volume,
              const std::vector<int>& point_particle, const std::vector<double>& particle_volume,
              const std::vector<Stencil>& stencils)
      : settings_(s) {
    if (!s.active()) return;
    if (s.kind == PairPenaltyKind::lammps) shape_ = PairPenaltyShape::lammps(support_radius);
    const double R0 = support_radius, cd = weight_integral(weight, dim);
    coef_.resize(stencils.size());
    self_.assign(stencils.size(), 0);
    for (std::size_t q = 0; q < stencils.size(); ++q)
      for (std::size_t k = 0; k < stencils[q].offset.size(); ++k) {
        const double R = stencils[q].offset[k].norm();
        if (stencils[q].particle[k] == point_particle[q] && R < 1e-9 * R0) self_[q] = k;
        const double VV = point_volume[q] * particle_volume[stencils[q].particle[k]];
        coef_[q].push_back(
            R < 1e-9 * R0 ? 0.0
                          : pair_constant(VV, R, R0, cd, weight, youngs_modulus, shear_modulus));
      }
  }

  bool active() const { return settings_.active(); }
  const PairPenaltySettings& settings() const { return settings_; }
  const PairPenaltyShape& shape() const { return shape_; }
  /// c_ij of point q's stencil entry k (N/m per m^(3-dim); 0 for the point's own particle).
  double constant(std::size_t q, std::size_t k) const { return coef_[q][k]; }
  std::size_t self(std::size_t q) const { return self_[q]; }

  /// The forces of point q through sink(k, f_k) for its stencil entries k (added to f_int): y(k)
  /// the current position of entry k minus any fixed point, F = F_i.
  template <class S, class Stencil, class Positions, class Sink>
  void point(std::size_t q, const Stencil& st, const Mat<dim, S>& F, const Positions& y,
             const Sink& sink) const {
    const std::size_t i = self_[q];
    const Vec<dim, S> yi = y(i);
    Vec<dim, S> fi = Vec<dim, S>::Constant(S(0.0));
    for (std::size_t k = 0; k < st.offset.size(); ++k) {
      if (coef_[q][k] == 0.0) continue;
      const Vec<dim, S> xij = y(k) - yi;
      const Vec<dim, S> eps = F * st.offset[k].template cast<S>() - xij;
      const Vec<dim, S> h = pair_penalty_half<dim, S>(coef_[q][k], shape_, eps, xij);
      fi += h;
      sink(k, Vec<dim, S>(-h));
    }
    sink(i, fi);
  }

private:
  double pair_constant(double VV, double R, double R0, double cd, WeightKind weight, double E,
                       double G) const {
    const double q = R / R0, a = settings_.amplitude;
    const double W = weight_value(weight, q) / (cd * std::pow(R0, dim)); // 1/m^d
    switch (settings_.kind) {
    case PairPenaltyKind::ganzenmueller:
      return a * VV * W * E / (R * R);
    case PairPenaltyKind::lammps:
      return 0.5 * a * VV * W * E / (R * R + 0.01 * R0 * R0);
    case PairPenaltyKind::sphinxsys: {
      const double dW =
          std::abs(weight_slope(weight, q)) / (cd * std::pow(R0, dim + 1)); // 1/m^(d+1)
      return a * VV * G * dW / R;
    }
    case PairPenaltyKind::none:
      break;
    }
    return 0.0;
  }

  PairPenaltySettings settings_;
  PairPenaltyShape shape_;
  std::vector<std::vector<double>> coef_;
  std::vector<std::size_t> self_;
};

} // namespace mfstab
