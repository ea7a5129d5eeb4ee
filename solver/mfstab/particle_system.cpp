#include "mfstab/particle_system.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace mfstab {

namespace {
double ramp(double t, double T) {
  return T > 0.0 ? std::min(t / T, 1.0) : 1.0;
}
} // namespace

double VelocityCondition::velocity(double t) const {
  return value * ramp(t, ramp_time);
}
double VelocityCondition::acceleration(double t) const {
  return (ramp_time > 0.0 && t < ramp_time) ? value / ramp_time : 0.0;
}
double NodalLoad::force(double t) const {
  return value * ramp(t, ramp_time);
}

template <int dim>
ParticleSystem<dim>::ParticleSystem(InternalForce<dim> force, double density,
                                    Mat<dim> cell_deformation)
    : force_(std::move(force)), cell_deformation_(cell_deformation) {
  if (!(density > 0.0)) throw InvalidInput("density = " + num(density) + " kg/m^3: must be > 0");
  const ParticleModel<dim>& m = force_.model();
  mass_.resize(size());
  for (std::size_t I = 0; I < m.num_particles(); ++I) {
    if (!(m.mass_volume[I] > 0.0))
      throw InvalidInput("particle " + std::to_string(I) + " has lumped volume " +
                         num(m.mass_volume[I]) + ": must be > 0");
    for (int a = 0; a < dim; ++a)
      mass_(I * dim + a) = density * m.mass_volume[I];
  }
  prescribed_.assign(size(), 0);
  f_ext_ = Eigen::VectorXd::Zero(size());
  f_wall_ = Eigen::VectorXd::Zero(size());
  committed_history_ = force_.initial_history();
  trial_history_ = committed_history_;
  reaction_ = Eigen::VectorXd::Zero(size());
  cfg_.cell_deformation = cell_deformation_;
  cfg_.x.resize(m.num_particles());
}

template <int dim>
void ParticleSystem<dim>::set_threads(int threads) {
  if (threads < 1 || threads > 256)
    throw InvalidInput("threads = " + std::to_string(threads) + ": allowed 1 to 256");
  threads_ = threads;
}

template <int dim>
void ParticleSystem<dim>::add_velocity_condition(VelocityCondition c) {
  const int n = static_cast<int>(force_.model().num_particles());
  if (c.component < 0 || c.component >= dim)
    throw InvalidInput("velocity condition on component " + std::to_string(c.component) +
                       ": allowed 0 to " + std::to_string(dim - 1));
  for (int I : c.particles) {
    if (I < 0 || I >= n)
      throw InvalidInput("velocity condition on particle " + std::to_string(I) + ": allowed 0 to " +
                         std::to_string(n - 1));
    prescribed_[I * dim + c.component] = 1;
  }
  velocity_.push_back(std::move(c));
}

template <int dim>
void ParticleSystem<dim>::add_load(NodalLoad l) {
  if (l.component < 0 || l.component >= dim)
    throw InvalidInput("load on component " + std::to_string(l.component) + ": allowed 0 to " +
                       std::to_string(dim - 1));
  loads_.push_back(std::move(l));
}

template <int dim>
void ParticleSystem<dim>::add_rigid_wall(RigidWall w) {
  if (w.component < 0 || w.component >= dim)
    throw InvalidInput("rigid wall normal to component " + std::to_string(w.component) +
                       ": allowed 0 to " + std::to_string(dim - 1));
  if (w.side != 1 && w.side != -1)
    throw InvalidInput("rigid wall side " + std::to_string(w.side) + ": allowed +1, -1");
  if (!(w.frequency > 0.0) || !std::isfinite(w.frequency))
    throw InvalidInput("rigid wall frequency " + num(w.frequency) + " rad/s: must be > 0");
  walls_.push_back(w);
  wall_force_.assign(walls_.size(), 0.0);
}

template <int dim>
void ParticleSystem<dim>::set_committed_history(const std::vector<double>& h) {
  if (h.size() != committed_history_.size())
    throw InvalidInput("history of " + std::to_string(h.size()) + " numbers; this model holds " +
                       std::to_string(committed_history_.size()));
  committed_history_ = h;
}

template <int dim>
double ParticleSystem<dim>::smallest_stretch() const {
  double lo = 1.0;
  for (const Mat<dim>& F : F_q_) {
    const Mat<dim> C = F.transpose() * F;
    Eigen::SelfAdjointEigenSolver<Mat<dim>> eig;
    eig.computeDirect(C, Eigen::EigenvaluesOnly);
    lo = std::min(lo, eig.eigenvalues()(0));
  }
  return std::sqrt(std::max(lo, 0.0));
}

template <int dim>
void ParticleSystem<dim>::accept_step() {
  committed_history_ = trial_history_;
}

template <int dim>
double ParticleSystem<dim>::equivalent_plastic_strain(std::size_t q) const {
  const HistoryMaterial* hm = force_.history_material();
  if (hm == nullptr || trial_history_.empty()) return 0.0;
  return hm->equivalent_plastic_strain(trial_history_.data() + q * hm->history_size());
}

template <int dim>
Configuration<dim> ParticleSystem<dim>::configuration(const Eigen::VectorXd& x) const {
  Configuration<dim> c;
  c.cell_deformation = cell_deformation_;
  c.x.resize(force_.model().num_particles());
  for (std::size_t I = 0; I < c.x.size(); ++I)
    c.x[I] = x.template segment<dim>(I * dim);
  return c;
}

template <int dim>
Eigen::VectorXd ParticleSystem<dim>::homogeneous_positions() const {
  Eigen::VectorXd x(size());
  const auto& X = force_.model().X;
  for (std::size_t I = 0; I < X.size(); ++I)
    x.template segment<dim>(I * dim) = cell_deformation_ * X[I];
  return x;
}

template <int dim>
void ParticleSystem<dim>::acceleration(double t, const Eigen::VectorXd& x, Eigen::VectorXd& a) {
  for (std::size_t I = 0; I < cfg_.x.size(); ++I)
    cfg_.x[I] = x.template segment<dim>(I * dim);
  cfg_.cell_deformation = cell_deformation_ + t * cell_rate_;
  force_.assemble(cfg_, f_int_, &F_q_, &P_q_, &workspace_, threads_, &committed_history_,
                  &trial_history_);
  // rigid walls: f = k_I p along the normal while the particle penetrates by p > 0
  f_wall_.setZero();
  wall_energy_ = 0.0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const RigidWall& wall = walls_[w];
    const double omega2 = wall.frequency * wall.frequency;
    wall_force_[w] = 0.0;
    for (std::size_t I = 0; I < cfg_.x.size(); ++I) {
      const int i = int(I) * dim + wall.component;
      const double p = wall.penetration(x(i));
      if (!(p > 0.0)) continue;
      const double k = mass_(i) * omega2;
      f_wall_(i) += wall.side * k * p;
      wall_force_[w] += k * p;
      wall_energy_ += 0.5 * k * p * p;
    }
  }
  f_ext_.setZero();
  for (const NodalLoad& l : loads_) {
    const double f = l.force(t);
    for (int I : l.particles)
      f_ext_(I * dim + l.component) += f;
  }
  a.resize(size());
  for (int i = 0; i < size(); ++i)
    a(i) = (f_ext_(i) + f_wall_(i) - f_int_[i / dim](i % dim)) / mass_(i);
  reaction_.setZero();
  for (const VelocityCondition& c : velocity_)
    for (int I : c.particles) {
      const int i = I * dim + c.component;
      a(i) = c.acceleration(t);
      reaction_(i) = mass_(i) * a(i) - (f_ext_(i) + f_wall_(i) - f_int_[I](c.component));
    }
}

template <int dim>
double ParticleSystem<dim>::elastic_energy() const {
  double E = 0.0;
  const auto& qs = force_.model().quadrature;
  const HistoryMaterial* hm = force_.history_material();
  for (std::size_t q = 0; q < qs.size() && q < F_q_.size(); ++q) {
    const Mat3 F3 = embed_in_3d<dim, double>(F_q_[q]);
    E += qs[q].volume * (hm ? hm->elastic_energy(F3, trial_history_.data() + q * hm->history_size())
                            : strain_energy(force_.material(), F3));
  }
  return E;
}

template <int dim>
double ParticleSystem<dim>::plastic_work() const {
  const HistoryMaterial* hm = force_.history_material();
  if (hm == nullptr) return 0.0;
  double W = 0.0;
  const auto& qs = force_.model().quadrature;
  for (std::size_t q = 0; q < qs.size() && q < F_q_.size(); ++q)
    W += qs[q].volume * hm->plastic_work(trial_history_.data() + q * hm->history_size());
  return W;
}

template <int dim>
double ParticleSystem<dim>::stabilisation_energy() const {
  return force_.stabilisation_energy(cfg_);
}

template <int dim>
double ParticleSystem<dim>::stored_energy() const {
  return elastic_energy() + plastic_work() + wall_energy_ + stabilisation_energy();
}

template <int dim>
void ParticleSystem<dim>::constrain_velocity(double t, Eigen::VectorXd& v) {
  for (const VelocityCondition& c : velocity_) {
    const double value = c.velocity(t);
    for (int I : c.particles)
      v(I * dim + c.component) = value;
  }
}

template <int dim>
double ParticleSystem<dim>::external_power(const Eigen::VectorXd& v) const {
  return (f_ext_ + reaction_).dot(v) + cell_power();
}

template <int dim>
double ParticleSystem<dim>::cell_power() const {
  // W(w; F_box) with x_I = F_box X_I + w_I: dW/dF_box at fixed w is sum_q V_q P_q (Lagrangian
  // kernel: F_q = F_box + sum_J w_J (x) g_J), at fixed x it is that less sum_I f_int,I (x) X_I
  if (cell_rate_.isZero() || P_q_.empty()) return 0.0;
  const ParticleModel<dim>& m = force_.model();
  double p = 0.0;
  for (std::size_t q = 0; q < m.quadrature.size() && q < P_q_.size(); ++q)
    p += m.quadrature[q].volume * P_q_[q].cwiseProduct(cell_rate_).sum();
  for (std::size_t I = 0; I < m.num_particles() && I < f_int_.size(); ++I)
    p -= f_int_[I].dot(cell_rate_ * m.X[I]);
  return p;
}

template class ParticleSystem<1>;
template class ParticleSystem<2>;
template class ParticleSystem<3>;

} // namespace mfstab
