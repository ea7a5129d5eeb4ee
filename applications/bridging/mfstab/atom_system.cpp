#include "mfstab/atom_system.hpp"

#include <cmath>

namespace mfstab {

template <int dim>
AtomSystem<dim>::AtomSystem(LennardJones potential, std::vector<Vec<dim>> X,
                            std::vector<Bond<dim>> bonds, std::vector<double> mass,
                            PeriodicBox<dim> box)
    : potential_(potential), X_(std::move(X)), bonds_(std::move(bonds)), box_(box) {
  potential_.check();
  if (mass.size() != X_.size())
    throw InvalidInput(std::to_string(mass.size()) + " atom masses for " +
                       std::to_string(X_.size()) + " atoms: one mass per atom");
  mass_.resize(size());
  for (std::size_t i = 0; i < X_.size(); ++i) {
    if (!(std::isfinite(mass[i]) && mass[i] > 0.0))
      throw InvalidInput("mass of atom " + std::to_string(i) + " = " + num(mass[i]) +
                         ": must be positive");
    for (int k = 0; k < dim; ++k)
      mass_(i * dim + k) = mass[i];
  }
  const int n = static_cast<int>(X_.size());
  for (const Bond<dim>& b : bonds_)
    if (b.i < 0 || b.j < 0 || b.i >= n || b.j >= n)
      throw InvalidInput("bond (" + std::to_string(b.i) + ", " + std::to_string(b.j) +
                         "): atoms are 0 to " + std::to_string(n - 1));
  fixed_.assign(X_.size(), 0);
  pos_.resize(X_.size());
}

template <int dim>
void AtomSystem<dim>::fix(const std::vector<int>& atoms) {
  for (int a : atoms) {
    if (a < 0 || a >= static_cast<int>(X_.size()))
      throw InvalidInput("fixed atom " + std::to_string(a) + ": atoms are 0 to " +
                         std::to_string(X_.size() - 1));
    fixed_[a] = 1;
  }
}

template <int dim>
void AtomSystem<dim>::unpack(const Eigen::VectorXd& x, std::vector<Vec<dim>>& pos) const {
  pos.resize(X_.size());
  for (std::size_t i = 0; i < X_.size(); ++i)
    pos[i] = x.template segment<dim>(i * dim);
}

template <int dim>
Eigen::VectorXd AtomSystem<dim>::reference_positions() const {
  Eigen::VectorXd x(size());
  for (std::size_t i = 0; i < X_.size(); ++i)
    x.template segment<dim>(i * dim) = X_[i];
  return x;
}

template <int dim>
void AtomSystem<dim>::acceleration(double, const Eigen::VectorXd& x, Eigen::VectorXd& a) {
  unpack(x, pos_);
  energy_ = pair_energy(potential_, bonds_, pos_, box_.cell, &out_);
  a.resize(size());
  for (std::size_t i = 0; i < X_.size(); ++i)
    for (int k = 0; k < dim; ++k)
      a(i * dim + k) = fixed_[i] ? 0.0 : out_.force[i](k) / mass_(i * dim + k);
}

template <int dim>
void AtomSystem<dim>::constrain_velocity(double, Eigen::VectorXd& v) {
  for (std::size_t i = 0; i < X_.size(); ++i)
    if (fixed_[i]) v.template segment<dim>(i * dim).setZero();
}

template <int dim>
double AtomSystem<dim>::energy(const Eigen::VectorXd& x, const Eigen::VectorXd& v) const {
  std::vector<Vec<dim>> pos;
  unpack(x, pos);
  return 0.5 * v.dot(mass_.cwiseProduct(v)) + pair_energy(potential_, bonds_, pos, box_.cell);
}

template <int dim>
std::vector<double> AtomSystem<dim>::atom_energies(const Eigen::VectorXd& x,
                                                   const Eigen::VectorXd& v) const {
  std::vector<Vec<dim>> pos;
  unpack(x, pos);
  PairOutputs<dim> out;
  pair_energy(potential_, bonds_, pos, box_.cell, &out);
  std::vector<double> e = out.atom_energy;
  for (std::size_t i = 0; i < X_.size(); ++i)
    for (int k = 0; k < dim; ++k)
      e[i] += 0.5 * mass_(i * dim + k) * v(i * dim + k) * v(i * dim + k);
  return e;
}

template class AtomSystem<1>;
template class AtomSystem<2>;
template class AtomSystem<3>;

} // namespace mfstab
