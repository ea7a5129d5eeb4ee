#include "mfstab/coupled_system.hpp"

#include "mfstab/types.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mfstab {

CoupledSystem::CoupledSystem(std::vector<SecondOrderSystem*> parts,
                             std::vector<Eigen::VectorXd> masses, std::vector<ConstraintRow> rows,
                             Eigen::VectorXd reference, CouplingOptions options)
    : parts_(std::move(parts)), reference_(std::move(reference)), rows_(std::move(rows)),
      options_(options) {
  if (masses.size() != parts_.size())
    throw InvalidInput(std::to_string(masses.size()) + " mass vectors for " +
                       std::to_string(parts_.size()) + " coupled parts: one per part");
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    offset_.push_back(size_);
    if (masses[p].size() != parts_[p]->size())
      throw InvalidInput("part " + std::to_string(p) + " has " + std::to_string(parts_[p]->size()) +
                         " unknowns and " + std::to_string(masses[p].size()) + " masses");
    size_ += parts_[p]->size();
  }
  mass_.resize(size_);
  for (std::size_t p = 0; p < parts_.size(); ++p)
    mass_.segment(offset_[p], masses[p].size()) = masses[p];
  for (int i = 0; i < size_; ++i)
    if (!(mass_(i) > 0.0))
      throw InvalidInput("coupled unknown " + std::to_string(i) + " has mass " + num(mass_(i)) +
                         ": must be positive (floor the weight)");
  if (reference_.size() != size_)
    throw InvalidInput("reference positions: " + std::to_string(reference_.size()) +
                       " values for " + std::to_string(size_) + " unknowns");
  std::map<int, int> col;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    if (rows_[r].index.size() != rows_[r].coefficient.size() || rows_[r].index.empty())
      throw InvalidInput("constraint " + std::to_string(r) +
                         ": needs as many coefficients as "
                         "indices, at least one");
    for (int i : rows_[r].index) {
      if (i < 0 || i >= size_)
        throw InvalidInput("constraint " + std::to_string(r) + " on unknown " + std::to_string(i) +
                           ": allowed 0 to " + std::to_string(size_ - 1));
      col.emplace(i, 0);
    }
  }
  int k = 0;
  for (auto& [i, c] : col) {
    c = k++;
    column_.push_back(i);
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t r = 0; r < rows_.size(); ++r)
    for (std::size_t j = 0; j < rows_[r].index.size(); ++j)
      entries.emplace_back(int(r), col[rows_[r].index[j]], rows_[r].coefficient[j]);
  Gc_.resize(rows_.size(), column_.size());
  Gc_.setFromTriplets(entries.begin(), entries.end()); // duplicates summed
  GcT_ = Gc_.transpose();
  minv_c_.resize(column_.size());
  for (std::size_t c = 0; c < column_.size(); ++c)
    minv_c_(c) = 1.0 / mass_(column_[c]);
  // A = G M^-1 G^T and its row-sum lumped diagonal.
  const Eigen::MatrixXd Gd = Eigen::MatrixXd(Gc_);
  const Eigen::MatrixXd A = Gd * minv_c_.asDiagonal() * Gd.transpose();
  lumped_ = A.rowwise().sum();
  for (int r = 0; r < lumped_.size(); ++r)
    if (!(lumped_(r) > 0.0))
      throw InvalidInput("constraint " + std::to_string(r) + ": row sum of the multiplier matrix " +
                         num(lumped_(r)) + " is not positive, the lumped solve is impossible");
  consistent_.compute(A);
  if (consistent_.info() != Eigen::Success)
    throw InvalidInput("the multiplier matrix G M^-1 G^T is singular: the constraints are "
                       "dependent");
  mu_ = Eigen::VectorXd::Zero(rows_.size());
}

void CoupledSystem::acceleration(double t, const Eigen::VectorXd& x, Eigen::VectorXd& a) {
  a.resize(size_);
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    const int n = parts_[p]->size();
    seg_x_ = x.segment(offset_[p], n);
    parts_[p]->acceleration(t, seg_x_, seg_a_);
    a.segment(offset_[p], n) = seg_a_;
  }
  x_last_ = x;
  t_last_ = t;
  have_x_ = true;
}

void CoupledSystem::constrain_velocity(double t, Eigen::VectorXd& v) {
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    const int n = parts_[p]->size();
    seg_v_ = v.segment(offset_[p], n);
    parts_[p]->constrain_velocity(t, seg_v_);
    v.segment(offset_[p], n) = seg_v_;
  }
  if (rows_.empty()) return;
  Eigen::VectorXd vc(column_.size());
  for (std::size_t c = 0; c < column_.size(); ++c)
    vc(c) = v(column_[c]);
  Eigen::VectorXd rhs = Gc_ * vc; // G v* - r
  const bool half_step = have_x_ && t != t_last_;
  if (options_.displacement_correction && half_step) {
    const double dt = 2.0 * (t - t_last_);
    rhs += displacement_residual(x_last_) / dt;
  }
  if (options_.matrix == MultiplierMatrix::consistent)
    mu_ = consistent_.solve(rhs);
  else
    mu_ = rhs.cwiseQuotient(lumped_);
  const Eigen::VectorXd dv = minv_c_.cwiseProduct(GcT_ * mu_);
  for (std::size_t c = 0; c < column_.size(); ++c)
    v(column_[c]) -= dv(c);
}

Eigen::VectorXd CoupledSystem::displacement_residual(const Eigen::VectorXd& x) const {
  Eigen::VectorXd uc(column_.size());
  for (std::size_t c = 0; c < column_.size(); ++c)
    uc(c) = x(column_[c]) - reference_(column_[c]);
  return Gc_ * uc;
}

Eigen::VectorXd CoupledSystem::velocity_residual(const Eigen::VectorXd& v) const {
  Eigen::VectorXd vc(column_.size());
  for (std::size_t c = 0; c < column_.size(); ++c)
    vc(c) = v(column_[c]);
  return Gc_ * vc;
}

} // namespace mfstab
