#include "mfstab/particle_system.hpp"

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
  force_.assemble(cfg_, f_int_, &F_q_, nullptr, &workspace_, threads_);
  f_ext_.setZero();
  for (const NodalLoad& l : loads_) {
    const double f = l.force(t);
    for (int I : l.particles)
      f_ext_(I * dim + l.component) += f;
  }
  a.resize(size());
  for (int i = 0; i < size(); ++i)
    a(i) = (f_ext_(i) - f_int_[i / dim](i % dim)) / mass_(i);
  reaction_.setZero();
  for (const VelocityCondition& c : velocity_)
    for (int I : c.particles) {
      const int i = I * dim + c.component;
      a(i) = c.acceleration(t);
      reaction_(i) = mass_(i) * a(i) - (f_ext_(i) - f_int_[I](c.component));
    }
}

template <int dim>
double ParticleSystem<dim>::stored_energy() const {
  double E = 0.0;
  const auto& qs = force_.model().quadrature;
  for (std::size_t q = 0; q < qs.size() && q < F_q_.size(); ++q)
    E += qs[q].volume * strain_energy(force_.material(), embed_in_3d<dim, double>(F_q_[q]));
  return E;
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
  return (f_ext_ + reaction_).dot(v);
}

template class ParticleSystem<1>;
template class ParticleSystem<2>;
template class ParticleSystem<3>;

} // namespace mfstab
