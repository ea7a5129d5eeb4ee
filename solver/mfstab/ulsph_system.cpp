#include "mfstab/ulsph_system.hpp"

namespace mfstab {

template <int dim>
UlsphSystem<dim>::UlsphSystem(const UlsphSettings& settings, UlsphPatch<dim> patch)
    : model_(settings), patch_(std::move(patch)) {}

template <int dim>
void UlsphSystem<dim>::rate(double, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
  ++evaluations_;
  ulsph_rates<dim>(model_, patch_, y, dydt);
}

template <int dim>
std::vector<bool> UlsphSystem<dim>::kicked() const {
  constexpr int m = UlsphLayout<dim>::unknowns;
  std::vector<bool> k(size(), false);
  for (int a = 0; a < patch_.particles(); ++a)
    for (int i = 0; i < dim; ++i)
      k[a * m + UlsphLayout<dim>::velocity + i] = true;
  return k;
}

template class UlsphSystem<2>;
template class UlsphSystem<3>;

} // namespace mfstab
