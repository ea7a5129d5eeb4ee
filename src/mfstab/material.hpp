// Hyperelastic materials written through the invariants of C = F^T F.
//
// Every material here is isotropic, psi = psi(I1, I2, I3) with I1 = tr C, I2 = (I1^2 - tr C^2)/2,
// I3 = det C. A material supplies psi and its first and second derivatives in (I1, I2, I3); the
// stresses and tangents follow generically:
//   S = 2 dpsi/dC = 2 (psi_1 + I1 psi_2) I - 2 psi_2 C + 2 I3 psi_3 C^-1   (second Piola-Kirchhoff)
//   P = F S = dpsi/dF                                                       (first Piola-Kirchhoff)
//   A_iJkL = dP_iJ/dF_kL = delta_ik S_JL + F_iI CC_IJLN F_kN,  CC = 4 d2psi/dC dC.
// All stresses in Pa, psi in J/m^3 (= Pa), F dimensionless. Computations are 3D; a 1D or 2D model
// embeds its F with identity in the remaining directions (uniaxial strain / plane strain).
//
// Materials:
//   PaperHyperelastic   paper eq. (10):
//                         psi = c1/2 I1 + c2/2 I2
//                               - [3/2 c1 I3^(1/3) + 3/2 c2 I3^(2/3) - lambda/4 (ln I3)^2];
//                       c1 = 0.1256 MPa, c2 = 0.01012 MPa, lambda = 10.12 MPa.
//   NeoHookean          psi = mu/2 (I1 - 3) - mu ln J + lambda/2 (ln J)^2, J = sqrt(I3).
//   StVenantKirchhoff   psi = lambda/2 (tr E)^2 + mu tr(E^2), E = (C - I)/2.
// Materials written directly in F (psi(F), P and A analytic; anisotropic, reduced LJ units; see
// cauchy_born.hpp):
//   CauchyBornTriangular  "cauchy-born-lj": the LJ triangular lattice, eq. (13)-(14), (19).
//   CauchyBornChain       "cauchy-born-lj-chain": the LJ chain, psi = phi(F11 r0)/r0.
// Example:
//   Material m = PaperHyperelastic{};
//   Mat3 P = first_piola(m, F);  Tensor4<3> A = tangent_moduli(m, F);
#pragma once

#include "mfstab/cauchy_born.hpp"
#include "mfstab/enum_names.hpp"
#include "mfstab/types.hpp"

#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <variant>

namespace mfstab {

/// psi and its derivatives with respect to the invariants (I1, I2, I3).
template <class S>
struct InvariantDerivatives {
  S psi;
  S d[3];     // dpsi/dI_a
  S dd[3][3]; // d2psi/dI_a dI_b
};

struct PaperHyperelastic {
  double c1 = 0.1256e6;    // Pa
  double c2 = 0.01012e6;   // Pa
  double lambda = 10.12e6; // Pa
  /// Eq. 10: psi (J/m^3) and its derivatives in (I1, I2, I3) (Pa).
  template <class S>
  InvariantDerivatives<S> invariants(const S& I1, const S& I2, const S& I3) const;
  /// Small-strain Lame moduli (derived by expanding eq. 10 about C = I): mu = c1 + c2,
  /// lambda_L = 2 lambda - 2/3 (c1 + c2).
  double shear_modulus() const { return c1 + c2; }
  double lame_lambda() const { return 2.0 * lambda - 2.0 / 3.0 * (c1 + c2); }
};

struct NeoHookean {
  double mu = 1.0e6;     // Pa
  double lambda = 1.0e6; // Pa
  template <class S>
  InvariantDerivatives<S> invariants(const S& I1, const S& I2, const S& I3) const;
  double shear_modulus() const { return mu; }
  double lame_lambda() const { return lambda; }
};

struct StVenantKirchhoff {
  double mu = 1.0e6;     // Pa
  double lambda = 1.0e6; // Pa
  template <class S>
  InvariantDerivatives<S> invariants(const S& I1, const S& I2, const S& I3) const;
  double shear_modulus() const { return mu; }
  double lame_lambda() const { return lambda; }
};

using Material = std::variant<PaperHyperelastic, NeoHookean, StVenantKirchhoff,
                              CauchyBornTriangular, CauchyBornChain>;

/// True for the materials written directly in F (members energy(F), first_piola(F), tangent(F,
/// plane_dim)); false for the invariant-based ones (member invariants(I1, I2, I3)).
template <class M>
constexpr bool is_direct_material =
    std::is_same_v<M, CauchyBornTriangular> || std::is_same_v<M, CauchyBornChain>;

/// The kinds of Material, in the variant's order.
enum class MaterialKind { paper, neo_hookean, stvk, cauchy_born_lj, cauchy_born_lj_chain };
constexpr std::array<EnumName<MaterialKind>, 5> names_of(MaterialKind) {
  using K = MaterialKind;
  return {{{K::paper, "paper"},
           {K::neo_hookean, "neo-hookean"},
           {K::stvk, "stvk"},
           {K::cauchy_born_lj, "cauchy-born-lj"},
           {K::cauchy_born_lj_chain, "cauchy-born-lj-chain"}}};
}
inline MaterialKind kind_of(const Material& m) {
  return static_cast<MaterialKind>(m.index());
}
/// "paper", "neo-hookean", "stvk", "cauchy-born-lj", "cauchy-born-lj-chain".
inline std::string material_name(const Material& m) {
  return to_string(kind_of(m));
}
/// Builds a material from its kind and Lame-type constants in Pa (ignored for "paper", which uses
/// the paper's constants, and for the Cauchy-Born materials, which use the reduced LJ potential
/// epsilon = sigma = 1, spacing r0 = 2^(1/6), cutoff 1.5 r0). Throws InvalidInput on non-positive
/// moduli.
Material make_material(MaterialKind kind, double mu = 1.0e6, double lambda = 1.0e6);
/// The same by name; throws InvalidInput "material = 'x': allowed are ..." on an unknown name.
Material make_material(const std::string& name, double mu = 1.0e6, double lambda = 1.0e6);

/// Small-strain shear modulus mu0 (Pa): the material's stiffness scale, used to make tolerances
/// physical.
double shear_modulus(const Material& m);
/// Small-strain Lame lambda (Pa).
double lame_lambda(const Material& m);

/// Strain energy density psi(F) in J/m^3.
double strain_energy(const Material& m, const Mat3& F);

/// First Piola-Kirchhoff stress P = dpsi/dF (Pa), for any scalar type (automatic differentiation).
template <class S>
Mat<3, S> first_piola(const Material& m, const Mat<3, S>& F);

/// Material tangent A_iJkL = dP_iJ/dF_kL (Pa), row i*3+J, column k*3+L. With plane_dim < 3 only the
/// entries with i, J, k, L < plane_dim are computed (the rest are zero): what a 1D or 2D model
/// needs.
Tensor4<3> tangent_moduli(const Material& m, const Mat3& F, int plane_dim = 3);

/// Embeds a dim x dim deformation gradient in 3D with identity in the remaining directions.
template <int dim, class S>
Mat<3, S> embed_in_3d(const Mat<dim, S>& F) {
  Mat<3, S> F3 = Mat<3, S>::Identity();
  F3.template topLeftCorner<dim, dim>() = F;
  return F3;
}

// ---- implementation
// --------------------------------------------------------------------------------

template <class S>
InvariantDerivatives<S> PaperHyperelastic::invariants(const S& I1, const S& I2, const S& I3) const {
  using std::log;
  using std::pow;
  const S a = pow(I3, 1.0 / 3.0), b = pow(I3, 2.0 / 3.0), l = log(I3);
  InvariantDerivatives<S> r;
  r.psi = 0.5 * c1 * I1 + 0.5 * c2 * I2 - (1.5 * c1 * a + 1.5 * c2 * b - 0.25 * lambda * l * l);
  r.d[0] = S(0.5 * c1);
  r.d[1] = S(0.5 * c2);
  r.d[2] = (-0.5 * c1 * a - c2 * b + 0.5 * lambda * l) / I3;
  for (auto& row : r.dd)
    for (auto& x : row)
      x = S(0.0);
  // d/dI3 of [-c1/2 I3^(-2/3) - c2 I3^(-1/3) + lambda/2 ln(I3) / I3]
  r.dd[2][2] = (c1 / 3.0 * a + c2 / 3.0 * b + 0.5 * lambda * (1.0 - l)) / (I3 * I3);
  return r;
}

template <class S>
InvariantDerivatives<S> NeoHookean::invariants(const S& I1, const S&, const S& I3) const {
  using std::log;
  const S l = log(I3); // = 2 ln J
  InvariantDerivatives<S> r;
  r.psi = 0.5 * mu * (I1 - 3.0) - 0.5 * mu * l + 0.125 * lambda * l * l;
  r.d[0] = S(0.5 * mu);
  r.d[1] = S(0.0);
  r.d[2] = (-0.5 * mu + 0.25 * lambda * l) / I3;
  for (auto& row : r.dd)
    for (auto& x : row)
      x = S(0.0);
  r.dd[2][2] = (0.5 * mu + 0.25 * lambda * (1.0 - l)) / (I3 * I3);
  return r;
}

template <class S>
InvariantDerivatives<S> StVenantKirchhoff::invariants(const S& I1, const S& I2, const S&) const {
  // tr E = (I1 - 3)/2, tr E^2 = (I1^2 - 2 I2 - 2 I1 + 3)/4
  const S trE = 0.5 * (I1 - 3.0);
  InvariantDerivatives<S> r;
  r.psi = 0.5 * lambda * trE * trE + 0.25 * mu * (I1 * I1 - 2.0 * I2 - 2.0 * I1 + 3.0);
  r.d[0] = 0.5 * lambda * trE + 0.25 * mu * (2.0 * I1 - 2.0);
  r.d[1] = S(-0.5 * mu);
  r.d[2] = S(0.0);
  for (auto& row : r.dd)
    for (auto& x : row)
      x = S(0.0);
  r.dd[0][0] = S(0.25 * lambda + 0.5 * mu);
  return r;
}

/// The invariants of C and the generic second Piola-Kirchhoff stress S(C).
template <class S, class M>
Mat<3, S> second_piola(const M& material, const Mat<3, S>& C) {
  const S I1 = C.trace();
  const S I2 = 0.5 * (I1 * I1 - (C * C).trace());
  const S I3 = C.determinant();
  const InvariantDerivatives<S> p = material.invariants(I1, I2, I3);
  const Mat<3, S> Cinv = C.inverse();
  const Mat<3, S> Id = Mat<3, S>::Identity();
  const Mat<3, S> Sm =
      (2.0 * (p.d[0] + I1 * p.d[1])) * Id - (2.0 * p.d[1]) * C + (2.0 * I3 * p.d[2]) * Cinv;
  return Sm;
}

template <class S>
Mat<3, S> first_piola(const Material& m, const Mat<3, S>& F) {
  return std::visit(
      [&](const auto& mat) -> Mat<3, S> {
        using M = std::decay_t<decltype(mat)>;
        if constexpr (is_direct_material<M>) {
          return mat.first_piola(F);
        } else {
          const Mat<3, S> C = F.transpose() * F;
          const Mat<3, S> Sm = second_piola(mat, C);
          return F * Sm;
        }
      },
      m);
}

} // namespace mfstab
