#include "mfstab/chain_coupling.hpp"

#include "mfstab/arrangement.hpp"
#include "mfstab/kernel.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

namespace {
constexpr double tiny = 1e-9; // relative slack on region bounds (positions are multiples of r0)
} // namespace

ChainModel::ChainModel(ChainSettings settings) : settings_(std::move(settings)) {
  settings_.validate();
  r0_ = settings_.potential.equilibrium_distance();
  X_M_ = (settings_.atoms - 1) * r0_;
  X_B_ = X_M_ - settings_.overlap * settings_.spacing * r0_;
  switch (settings_.kind) {
  case ChainModelKind::full_md:
    build_full();
    break;
  case ChainModelKind::bridging:
    build_bridging();
    break;
  case ChainModelKind::handshake:
    build_handshake();
    break;
  }
  if (settings_.fixed_ends) {
    atoms_->fix({0});
    if (settings_.kind == ChainModelKind::full_md) atoms_->fix({settings_.full_atoms - 1});
    if (particles_) {
      VelocityCondition c;
      c.particles = {static_cast<int>(particles_->force().model().num_particles()) - 1};
      particles_->add_velocity_condition(c);
    }
    if (elements_) elements_->fix(elements_->size() - 1);
  }
  const Eigen::VectorXd X = atoms_->reference_positions();
  atom_reference_energy_ = atoms_->atom_energies(X, Eigen::VectorXd::Zero(X.size()));
}

double ChainModel::bond_stiffness() const {
  return settings_.potential.second_derivative(r0_);
}
double ChainModel::wave_speed() const {
  return r0_ * std::sqrt(bond_stiffness() / settings_.atom_mass);
}

void ChainModel::build_full() {
  std::vector<Vec<1>> X(settings_.full_atoms);
  for (int a = 0; a < settings_.full_atoms; ++a)
    X[a](0) = a * r0_;
  std::vector<Bond<1>> bonds = find_bonds<1>(X, PeriodicBox<1>{}, settings_.potential.cutoff);
  atoms_ = std::make_unique<AtomSystem<1>>(settings_.potential, X, bonds,
                                           std::vector<double>(X.size(), settings_.atom_mass));
  system_ = atoms_.get();
}

std::vector<double> ChainModel::atom_weights() const {
  std::vector<double> beta(settings_.atoms, 1.0);
  for (int a = 0; a < settings_.atoms; ++a) {
    const double X = a * r0_;
    if (X >= X_B_ - tiny * r0_) {
      const double s = std::clamp((X - X_B_) / (X_M_ - X_B_), 0.0, 1.0);
      beta[a] = settings_.md_weight[0] + s * (settings_.md_weight[1] - settings_.md_weight[0]);
    }
  }
  return beta;
}

void ChainModel::shape_functions(double X, std::vector<int>& J, std::vector<double>& N) const {
  J.clear();
  N.clear();
  const ParticleModel<1>& m = particles_->force().model();
  const double R0 = particles_->force().support_radius();
  std::vector<Vec<1>> offsets;
  const double x_local = X - X_B_; // the continuum's reference frame starts at X_B
  for (std::size_t I = 0; I < m.num_particles(); ++I) {
    const double d = m.X[I](0) - x_local;
    if (std::abs(d) < R0) {
      J.push_back(static_cast<int>(I));
      offsets.push_back(Vec<1>(d));
    }
  }
  const std::string where = "X = " + num(X / r0_) + " r0";
  if (J.size() < 2)
    throw InvalidInput("the atom at " + where +
                       " is not covered by the continuum's shape functions (" +
                       std::to_string(J.size()) + " particle(s) within R0 = " + num(R0 / r0_) +
                       " r0): it must lie inside the continuum with at least two neighbours");
  const KernelAtPoint<1, double> k =
      evaluate_kernel<1, double>(offsets, settings_.kernel.weight, R0, GradientKind::shepard);
  N = k.w; // eq. 2 (Shepard, eq. 3)
  if (settings_.functions == ConstraintFunctions::linear) {
    double m0 = 0, m1 = 0, m2 = 0;
    for (std::size_t i = 0; i < N.size(); ++i) {
      const double d = offsets[i](0);
      m0 += N[i];
      m1 += N[i] * d;
      m2 += N[i] * d * d;
    }
    const double det = m0 * m2 - m1 * m1;
    if (!(det > 1e-10 * m2 * m0))
      throw InvalidInput("the atom at " + where +
                         ": the continuum's linear moment matrix is singular there (det " +
                         num(det) + "), not covered by the shape functions");
    const double c0 = m2 / det, c1 = -m1 / det;
    for (std::size_t i = 0; i < N.size(); ++i)
      N[i] *= c0 + c1 * offsets[i](0);
  }
}

void ChainModel::build_bridging() {
  const double h = settings_.spacing * r0_;
  // the atoms, weighted by beta (eq. 16)
  const std::vector<double> beta = atom_weights();
  std::vector<Vec<1>> X(settings_.atoms);
  std::vector<double> mass(settings_.atoms);
  for (int a = 0; a < settings_.atoms; ++a) {
    X[a](0) = a * r0_;
    mass[a] = std::max(beta[a], settings_.weight_floor) * settings_.atom_mass;
  }
  std::vector<Bond<1>> bonds = find_bonds<1>(X, PeriodicBox<1>{}, settings_.potential.cutoff);
  for (Bond<1>& b : bonds)
    b.weight = 0.5 * (beta[b.i] + beta[b.j]);
  atoms_ = std::make_unique<AtomSystem<1>>(settings_.potential, X, bonds, mass);

  // the meshfree continuum on [X_B, X_B + (particles - 1) h], in its own frame starting at X_B,
  // energies weighted by beta^C through the quadrature volumes, masses through V^0
  ParticleModel<1> model = make_chain(settings_.particles - 1, h, settings_.integration, false);
  auto betaC = [&](double x_local) {
    const double s = std::clamp(x_local / (X_M_ - X_B_), 0.0, 1.0);
    return settings_.continuum_weight[0] +
           s * (settings_.continuum_weight[1] - settings_.continuum_weight[0]);
  };
  for (QuadraturePoint<1>& q : model.quadrature)
    q.volume *= betaC(q.X(0));
  for (std::size_t I = 0; I < model.num_particles(); ++I)
    model.mass_volume[I] *= std::max(betaC(model.X[I](0)), settings_.weight_floor);
  const double rho = settings_.atom_mass / r0_;
  InternalForce<1> force(model, settings_.kernel, settings_.material);
  particles_ = std::make_unique<ParticleSystem<1>>(std::move(force), rho, Mat<1>::Identity());

  // eq. 17 on every atom of the overlap: sum_J N_J(X_a) u_J - d_a = 0
  const int np = particles_->size();
  atom_offset_ = np;
  std::vector<ConstraintRow> rows;
  std::vector<int> J;
  std::vector<double> N;
  for (int a = 0; a < settings_.atoms; ++a) {
    const double Xa = a * r0_;
    if (Xa < X_B_ - tiny * r0_ || Xa > X_M_ + tiny * r0_) continue;
    shape_functions(Xa, J, N);
    ConstraintRow row;
    for (std::size_t k = 0; k < J.size(); ++k) {
      row.index.push_back(J[k]);
      row.coefficient.push_back(N[k]);
    }
    row.index.push_back(np + a);
    row.coefficient.push_back(-1.0);
    rows.push_back(std::move(row));
  }
  Eigen::VectorXd ref(np + atoms_->size());
  ref << particles_->homogeneous_positions(), atoms_->reference_positions();
  coupled_ = std::make_unique<CoupledSystem>(
      std::vector<SecondOrderSystem*>{particles_.get(), atoms_.get()},
      std::vector<Eigen::VectorXd>{particles_->mass(), atoms_->mass()}, std::move(rows), ref,
      settings_.coupling);
  system_ = coupled_.get();
}

void ChainModel::build_handshake() {
  const double h = settings_.spacing * r0_;
  const int nA = settings_.atoms, aH = nA - 1 - settings_.band;
  X_B_ = aH * r0_; // the band [X_H, X_M] is this model's coupling region
  // atoms: bonds in the band weigh 1/2; an atom's mass weight is the mean of its bonds' weights
  // from the band on (so that atom and node masses add up to m on every shared site)
  std::vector<Vec<1>> X(nA);
  for (int a = 0; a < nA; ++a)
    X[a](0) = a * r0_;
  std::vector<Bond<1>> bonds = find_bonds<1>(X, PeriodicBox<1>{}, settings_.potential.cutoff);
  std::vector<double> left(nA, 0.0), right(nA, 0.0);
  for (Bond<1>& b : bonds) {
    b.weight = (b.i >= aH && b.j >= aH) ? 0.5 : 1.0;
    right[b.i] = b.weight;
    left[b.j] = b.weight;
  }
  std::vector<double> mass(nA, settings_.atom_mass);
  for (int a = aH; a < nA; ++a)
    mass[a] = 0.5 * (left[a] + right[a]) * settings_.atom_mass;
  atoms_ = std::make_unique<AtomSystem<1>>(settings_.potential, X, bonds, mass);

  // finite elements: nodes on the band's atoms, then graded from r0 to h (or h at once), up to
  // the end of the bridging model's continuum
  const double X_end = X_M_ - settings_.overlap * h + (settings_.particles - 1) * h;
  std::vector<double> nodes, weight;
  for (int a = aH; a < nA; ++a)
    nodes.push_back(a * r0_);
  for (int e = 0; e < settings_.band; ++e)
    weight.push_back(0.5);
  double L = settings_.graded ? std::min(r0_ * settings_.grading, h) : h;
  while (nodes.back() + L < X_end - 0.5 * L) {
    nodes.push_back(nodes.back() + L);
    weight.push_back(1.0);
    L = std::min(L * settings_.grading, h);
  }
  nodes.push_back(X_end);
  weight.push_back(1.0);
  elements_ = std::make_unique<FiniteElementChain>(nodes, weight, settings_.material,
                                                   settings_.atom_mass / r0_);
  // the band's atoms are its nodes: d_a - u_J = 0
  const int nn = elements_->size();
  atom_offset_ = nn;
  std::vector<ConstraintRow> rows;
  for (int k = 0; k <= settings_.band; ++k)
    rows.push_back(ConstraintRow{{k, nn + aH + k}, {1.0, -1.0}});
  Eigen::VectorXd ref(nn + atoms_->size());
  ref << Eigen::Map<const Eigen::VectorXd>(nodes.data(), nn), atoms_->reference_positions();
  CouplingOptions opt = settings_.coupling;
  opt.matrix = MultiplierMatrix::consistent; // identical DOFs: the exact (and diagonal) solve
  coupled_ = std::make_unique<CoupledSystem>(
      std::vector<SecondOrderSystem*>{elements_.get(), atoms_.get()},
      std::vector<Eigen::VectorXd>{elements_->mass(), atoms_->mass()}, std::move(rows), ref, opt);
  system_ = coupled_.get();
}

LeapfrogState ChainModel::initial_state() const {
  LeapfrogState s;
  if (coupled_) {
    Eigen::VectorXd x(system_->size());
    if (particles_)
      x << particles_->homogeneous_positions(), atoms_->reference_positions();
    else
      x << Eigen::Map<const Eigen::VectorXd>(elements_->reference().data(), elements_->size()),
          atoms_->reference_positions();
    s.x = x;
  } else {
    s.x = atoms_->reference_positions();
  }
  s.v = Eigen::VectorXd::Zero(s.x.size());
  const double K = bond_stiffness();
  for (std::size_t a = 0; a < atoms_->reference().size(); ++a) {
    double u, v;
    settings_.wave.evaluate(atoms_->reference()[a](0), r0_, K, settings_.atom_mass, u, v);
    s.x(atom_offset_ + a) += u;
    s.v(atom_offset_ + a) = v;
  }
  return s;
}

LeapfrogState ChainModel::uniform_strain_state(double strain) const {
  LeapfrogState s = initial_state();
  s.v.setZero();
  for (std::size_t a = 0; a < atoms_->reference().size(); ++a)
    s.x(atom_offset_ + a) = (1.0 + strain) * atoms_->reference()[a](0);
  if (particles_) {
    const ParticleModel<1>& m = particles_->force().model();
    for (std::size_t I = 0; I < m.num_particles(); ++I)
      s.x(I) = m.X[I](0) + strain * (X_B_ + m.X[I](0)); // local frame, global displacement
  }
  if (elements_)
    for (int J = 0; J < elements_->size(); ++J)
      s.x(J) = (1.0 + strain) * elements_->reference()[J];
  return s;
}

ChainEnergies ChainModel::energies(const Eigen::VectorXd& x, const Eigen::VectorXd& v) const {
  ChainEnergies E;
  auto add = [&](double X, double e) {
    if (X < X_B_ - tiny * r0_)
      E.molecular += e;
    else if (X > X_M_ + tiny * r0_)
      E.continuum += e;
    else
      E.overlap += e;
  };
  const int na = atoms_->size();
  const std::vector<double> ea =
      atoms_->atom_energies(x.segment(atom_offset_, na), v.segment(atom_offset_, na));
  for (int a = 0; a < na; ++a)
    add(atoms_->reference()[a](0), ea[a] - atom_reference_energy_[a]);
  if (particles_) {
    const ParticleModel<1>& m = particles_->force().model();
    const Configuration<1> cfg = particles_->configuration(x.head(particles_->size()));
    std::vector<Vec<1>> f;
    std::vector<Mat<1>> F;
    particles_->force().assemble(cfg, f, &F);
    const Material& mat = particles_->force().material();
    const double psi0 = strain_energy(mat, Mat3::Identity());
    for (std::size_t q = 0; q < m.quadrature.size(); ++q)
      add(X_B_ + m.quadrature[q].X(0),
          m.quadrature[q].volume * (strain_energy(mat, embed_in_3d<1, double>(F[q])) - psi0));
    for (std::size_t I = 0; I < m.num_particles(); ++I)
      add(X_B_ + m.X[I](0), 0.5 * particles_->mass()(I) * v(I) * v(I));
  }
  if (elements_) {
    const int nn = elements_->size();
    const std::vector<double>& X = elements_->reference();
    const std::vector<double> ee = elements_->element_energies(x.head(nn));
    for (std::size_t e = 0; e < ee.size(); ++e)
      add(0.5 * (X[e] + X[e + 1]), ee[e]);
    for (int J = 0; J < nn; ++J)
      add(X[J], 0.5 * elements_->mass()(J) * v(J) * v(J));
  }
  return E;
}

std::vector<std::array<double, 2>> ChainModel::atom_displacements(const Eigen::VectorXd& x) const {
  std::vector<std::array<double, 2>> out;
  for (std::size_t a = 0; a < atoms_->reference().size(); ++a) {
    const double X = atoms_->reference()[a](0);
    out.push_back({X, x(atom_offset_ + a) - X});
  }
  return out;
}

std::vector<std::array<double, 2>>
ChainModel::continuum_displacements(const Eigen::VectorXd& x) const {
  std::vector<std::array<double, 2>> out;
  if (particles_) {
    const ParticleModel<1>& m = particles_->force().model();
    std::vector<int> J;
    std::vector<double> N;
    for (std::size_t I = 0; I < m.num_particles(); ++I) {
      const double X = X_B_ + m.X[I](0);
      if (X <= X_M_ + tiny * r0_) continue;
      shape_functions(X, J, N);
      double u = 0.0;
      for (std::size_t k = 0; k < J.size(); ++k)
        u += N[k] * (x(J[k]) - m.X[J[k]](0));
      out.push_back({X, u});
    }
  }
  if (elements_) {
    const std::vector<double>& X = elements_->reference();
    for (std::size_t J = 0; J < X.size(); ++J)
      if (X[J] > X_M_ + tiny * r0_) out.push_back({X[J], x(J) - X[J]});
  }
  return out;
}

double ChainModel::constraint_residual(const Eigen::VectorXd& x) const {
  if (!coupled_ || coupled_->num_constraints() == 0) return 0.0;
  return coupled_->displacement_residual(x).cwiseAbs().maxCoeff();
}

int ChainModel::num_constraints() const {
  return coupled_ ? coupled_->num_constraints() : 0;
}

} // namespace mfstab
