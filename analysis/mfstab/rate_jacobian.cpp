#include "mfstab/rate_jacobian.hpp"

namespace mfstab {

template <int dim>
ComplexDynMat bloch_matrix(const BlochOperator<dim>& op, const Vec<dim>& xi) {
  using C = std::complex<double>;
  const double pi = std::acos(-1.0);
  ComplexDynMat J = ComplexDynMat::Zero(op.unknowns, op.unknowns);
  for (const typename BlochOperator<dim>::Block& b : op.blocks) {
    const double phase = pi * xi.dot(b.n.template cast<double>());
    J += b.J.template cast<C>() * C(std::cos(phase), std::sin(phase));
  }
  return J;
}

template <int dim>
Vec<dim> wave_vector(const BlochOperator<dim>& op, const Vec<dim>& xi) {
  return std::acos(-1.0) * op.lattice.transpose().inverse() * xi;
}

template ComplexDynMat bloch_matrix<2>(const BlochOperator<2>&, const Vec<2>&);
template ComplexDynMat bloch_matrix<3>(const BlochOperator<3>&, const Vec<3>&);
template Vec<2> wave_vector<2>(const BlochOperator<2>&, const Vec<2>&);
template Vec<3> wave_vector<3>(const BlochOperator<3>&, const Vec<3>&);

} // namespace mfstab
