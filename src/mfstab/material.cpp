#include "mfstab/material.hpp"

namespace mfstab {

// kind_of reads the variant's index as a MaterialKind: the two orders are one
static_assert(std::is_same_v<std::variant_alternative_t<int(MaterialKind::paper), Material>,
                             PaperHyperelastic>);
static_assert(std::is_same_v<std::variant_alternative_t<int(MaterialKind::neo_hookean), Material>,
                             NeoHookean>);
static_assert(std::is_same_v<std::variant_alternative_t<int(MaterialKind::stvk), Material>,
                             StVenantKirchhoff>);
static_assert(
    std::is_same_v<std::variant_alternative_t<int(MaterialKind::cauchy_born_lj), Material>,
                   CauchyBornTriangular>);
static_assert(
    std::is_same_v<std::variant_alternative_t<int(MaterialKind::cauchy_born_lj_chain), Material>,
                   CauchyBornChain>);

Material make_material(MaterialKind kind, double mu, double lambda) {
  switch (kind) {
  case MaterialKind::paper:
    return PaperHyperelastic{};
  case MaterialKind::cauchy_born_lj:
    return CauchyBornTriangular{};
  case MaterialKind::cauchy_born_lj_chain:
    return CauchyBornChain{};
  case MaterialKind::neo_hookean:
  case MaterialKind::stvk:
    break;
  }
  if (!(mu > 0.0)) throw InvalidInput("shear modulus mu = " + num(mu) + " Pa: must be > 0");
  if (!(lambda > -2.0 / 3.0 * mu))
    throw InvalidInput("Lame lambda = " + num(lambda) +
                       " Pa: must exceed -2/3 mu (positive bulk modulus)");
  if (kind == MaterialKind::neo_hookean) return NeoHookean{mu, lambda};
  return StVenantKirchhoff{mu, lambda};
}

Material make_material(const std::string& name, double mu, double lambda) {
  return make_material(parse_enum<MaterialKind>(name, "material"), mu, lambda);
}

double shear_modulus(const Material& m) {
  return std::visit([](const auto& x) { return x.shear_modulus(); }, m);
}
double lame_lambda(const Material& m) {
  return std::visit([](const auto& x) { return x.lame_lambda(); }, m);
}

double strain_energy(const Material& m, const Mat3& F) {
  return std::visit(
      [&](const auto& mat) {
        using M = std::decay_t<decltype(mat)>;
        if constexpr (is_direct_material<M>) {
          return mat.energy(F);
        } else {
          const Mat3 C = F.transpose() * F;
          const double I1 = C.trace();
          const double I2 = 0.5 * (I1 * I1 - (C * C).trace());
          return mat.invariants(I1, I2, C.determinant()).psi;
        }
      },
      m);
}

namespace {

// CC_IJKL = 4 d2psi/dC_IJ dC_KL (minor- and major-symmetric), as a 9 x 9 matrix (row I*3+J); only
// the entries with J, K < plane_dim, which A_iJkL = ... F_iI CC_IJLN F_kN needs for J, L <
// plane_dim.
template <class M>
Tensor4<3> material_elasticity(const M& mat, const Mat3& C, int plane_dim) {
  const double I1 = C.trace();
  const double I2 = 0.5 * (I1 * I1 - (C * C).trace());
  const double I3 = C.determinant();
  const InvariantDerivatives<double> p = mat.invariants(I1, I2, I3);
  const Mat3 Ci = C.inverse();
  const Mat3 Id = Mat3::Identity();
  const Mat3 G[3] = {Id, I1 * Id - C, I3 * Ci}; // dI_a / dC
  Tensor4<3> CC = Tensor4<3>::Zero();
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < plane_dim; ++J)
      for (int K = 0; K < plane_dim; ++K)
        for (int L = 0; L < 3; ++L) {
          double v = 0.0;
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
              v += p.dd[a][b] * G[a](I, J) * G[b](K, L);
          const double sym_id = 0.5 * (Id(I, K) * Id(J, L) + Id(I, L) * Id(J, K));
          v += p.d[1] * (Id(I, J) * Id(K, L) - sym_id); // dG2/dC
          v += p.d[2] * I3 *
               (Ci(I, J) * Ci(K, L) - 0.5 * (Ci(I, K) * Ci(J, L) + Ci(I, L) * Ci(J, K))); // dG3/dC
          CC(I * 3 + J, K * 3 + L) = 4.0 * v;
        }
  return CC;
}

// A_iJkL = delta_ik S_JL + F_iI CC_IJLN F_kN for an invariant-based material.
template <class M>
Tensor4<3> invariant_tangent(const M& mat, const Mat3& F, int plane_dim) {
  const Mat3 C = F.transpose() * F;
  const Mat3 Sm = second_piola(mat, C);
  const Tensor4<3> CC = material_elasticity(mat, C, plane_dim);
  Tensor4<3> A = Tensor4<3>::Zero();
  const int d = plane_dim;
  for (int i = 0; i < d; ++i)
    for (int J = 0; J < d; ++J)
      for (int k = 0; k < d; ++k)
        for (int L = 0; L < d; ++L) {
          double v = (i == k) ? Sm(J, L) : 0.0;
          for (int I = 0; I < 3; ++I)
            for (int N = 0; N < 3; ++N)
              v += F(i, I) * CC(I * 3 + J, L * 3 + N) * F(k, N);
          A(i * 3 + J, k * 3 + L) = v;
        }
  return A;
}

} // namespace

Tensor4<3> tangent_moduli(const Material& m, const Mat3& F, int plane_dim) {
  if (plane_dim < 1 || plane_dim > 3)
    throw InvalidInput("plane dimension " + std::to_string(plane_dim) + ": allowed 1, 2, 3");
  return std::visit(
      [&](const auto& mat) {
        using M = std::decay_t<decltype(mat)>;
        if constexpr (is_direct_material<M>)
          return mat.tangent(F, plane_dim);
        else
          return invariant_tangent(mat, F, plane_dim);
      },
      m);
}

} // namespace mfstab
