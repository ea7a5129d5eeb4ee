#include "mfstab/fe_chain.hpp"

#include <cmath>

namespace mfstab {

FiniteElementChain::FiniteElementChain(std::vector<double> X, std::vector<double> weight,
                                       Material material, double density)
    : X_(std::move(X)), weight_(std::move(weight)), material_(std::move(material)) {
  if (X_.size() < 2) throw InvalidInput("a finite-element chain needs at least 2 nodes");
  if (weight_.size() + 1 != X_.size())
    throw InvalidInput(std::to_string(weight_.size()) + " element weights for " +
                       std::to_string(X_.size() - 1) + " elements: one per element");
  if (!(density > 0.0)) throw InvalidInput("density = " + num(density) + ": must be positive");
  mass_ = Eigen::VectorXd::Zero(X_.size());
  for (std::size_t e = 0; e + 1 < X_.size(); ++e) {
    const double L = X_[e + 1] - X_[e];
    if (!(L > 0.0))
      throw InvalidInput("element " + std::to_string(e) + " has length " + num(L) +
                         ": node positions must increase");
    if (!(weight_[e] >= 0.0 && weight_[e] <= 1.0))
      throw InvalidInput("element " + std::to_string(e) + " weight " + num(weight_[e]) +
                         ": allowed 0 to 1");
    mass_(e) += 0.5 * weight_[e] * density * L;
    mass_(e + 1) += 0.5 * weight_[e] * density * L;
  }
  for (int J = 0; J < mass_.size(); ++J)
    if (!(mass_(J) > 0.0))
      throw InvalidInput("node " + std::to_string(J) + " has no mass (all its elements weigh 0)");
  fixed_.assign(X_.size(), 0);
}

void FiniteElementChain::fix(int J) {
  if (J < 0 || J >= size())
    throw InvalidInput("fixed node " + std::to_string(J) + ": nodes are 0 to " +
                       std::to_string(size() - 1));
  fixed_[J] = 1;
}

void FiniteElementChain::constrain_velocity(double, Eigen::VectorXd& v) {
  for (int J = 0; J < size(); ++J)
    if (fixed_[J]) v(J) = 0.0;
}

void FiniteElementChain::acceleration(double, const Eigen::VectorXd& x, Eigen::VectorXd& a) {
  a = Eigen::VectorXd::Zero(size());
  for (std::size_t e = 0; e + 1 < X_.size(); ++e) {
    const double L = X_[e + 1] - X_[e];
    Mat3 F = Mat3::Identity();
    F(0, 0) = (x(e + 1) - x(e)) / L;
    if (!(F(0, 0) > 0.0))
      throw DegenerateDiscretisation("element " + std::to_string(e) +
                                     " inverted (F = " + num(F(0, 0)) + ")");
    const double P = weight_[e] * first_piola<double>(material_, F)(0, 0);
    a(e) += P;
    a(e + 1) -= P;
  }
  a.array() /= mass_.array();
  for (int J = 0; J < size(); ++J)
    if (fixed_[J]) a(J) = 0.0;
}

std::vector<double> FiniteElementChain::element_energies(const Eigen::VectorXd& x) const {
  std::vector<double> E(weight_.size());
  for (std::size_t e = 0; e < weight_.size(); ++e) {
    const double L = X_[e + 1] - X_[e];
    Mat3 F = Mat3::Identity();
    F(0, 0) = (x(e + 1) - x(e)) / L;
    E[e] =
        weight_[e] * L * (strain_energy(material_, F) - strain_energy(material_, Mat3::Identity()));
  }
  return E;
}

} // namespace mfstab
