// The meshfree nanoplate (paper section 4.2, issue 12): the closed-form Lagrangian tangent against
// the AD tangent, the patch test of the quasi-static solve (a homogeneous stretch reproduces the
// Cauchy-Born stress to round-off), Newton's quadratic convergence, and the l2 error against
// LAMMPS falling from 400 to 900 particles (skipped with a message where lmp is missing).
#include "mfstab/all_scene_kinds.hpp"
#include "mfstab/finite_body.hpp"
#include "mfstab/finite_body_problem.hpp"
#include "mfstab/nanoplate_comparison.hpp"
#include "mfstab/sparse_tangent.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <unistd.h>

using namespace mfstab;

namespace {

NanoplateSettings small_plate(double crack_fraction) {
  NanoplateSettings p;
  p.atoms_x = 24, p.atoms_y = 28, p.crack_fraction = crack_fraction;
  p.strain = 0.01, p.steps = 2;
  p.validate();
  return p;
}

// positions X + a smooth non-affine field, to test away from the reference state (sigma)
Configuration<2> wavy(const ParticleModel<2>& m, double amplitude) {
  Configuration<2> c;
  for (const Vec<2>& X : m.X)
    c.x.push_back(X + amplitude * Vec<2>(std::sin(0.21 * X(1)) + 0.3 * std::cos(0.13 * X(0)),
                                         0.5 * std::sin(0.17 * X(0) + 0.11 * X(1))));
  return c;
}

} // namespace

TEST_CASE("Nanoplate: the closed-form Lagrangian tangent equals the AD tangent", "[nanoplate]") {
  const NanoplateSettings p = small_plate(0.5);
  const NanoplateModel m = build_nanoplate(p, 10);
  const Configuration<2> c = wavy(m.force->model(), 0.1);
  const Eigen::SparseMatrix<double> Kad = assemble_tangent<2>(*m.force, c);
  const Eigen::SparseMatrix<double> Kcf = assemble_lagrangian_tangent<2>(*m.force, c);
  const double scale = Eigen::MatrixXd(Kad).cwiseAbs().maxCoeff();
  CHECK(Eigen::MatrixXd(Kad - Kcf).cwiseAbs().maxCoeff() < 1e-12 * scale);
  // restricted to the free unknowns: the same entries, renumbered
  std::vector<int> slot(m.fixed.size(), -1);
  std::vector<int> free;
  for (std::size_t i = 0; i < m.fixed.size(); ++i)
    if (!m.fixed[i]) slot[i] = int(free.size()), free.push_back(int(i));
  LagrangianTangent<2> t(*m.force, slot);
  const Eigen::MatrixXd Kff = Eigen::MatrixXd(t.assemble(c)), K = Eigen::MatrixXd(Kad);
  REQUIRE(Kff.rows() == Eigen::Index(free.size()));
  double d = 0.0;
  for (std::size_t i = 0; i < free.size(); ++i)
    for (std::size_t j = 0; j < free.size(); ++j)
      d = std::max(d, std::abs(Kff(i, j) - K(free[i], free[j])));
  CHECK(d < 1e-12 * scale);
}

TEST_CASE("Nanoplate: the uncracked plate under a homogeneous stretch carries the Cauchy-Born "
          "stress (patch test of the quasi-static solve)",
          "[nanoplate]") {
  const NanoplateSettings p = small_plate(0.0);
  NanoplateModel m = build_nanoplate(p, 20);
  const ParticleModel<2>& model = m.force->model();
  Mat<2> F;
  F << 1.012, 0.004, -0.003, 0.985;
  const double W = p.width(), H = p.height(), h = model.spacing;
  const double R0 = m.force->support_radius();
  auto edge_distance = [&](const Vec<2>& X) {
    return std::min(std::min(X(0), W - X(0)), std::min(X(1), H - X(1)));
  };
  // x = F X: the internal force vanishes at every particle whose quadrature points (within R0)
  // all have untruncated stencils, i.e. 2 R0 or more from the edge; nearer the free edges the
  // stress-point quadrature does not integrate the corrected gradients exactly (no patch test
  // there), so a plate prescribed on its outer row only is not exactly homogeneous
  const Configuration<2> cF = homogeneous_configuration(model, F);
  const std::vector<Vec<2>> f = m.force->assemble(cF);
  const Mat3 P = p.material.first_piola(embed_in_3d<2, double>(F));
  const double force_scale = P.cwiseAbs().maxCoeff() * h; // |P| h, a stress times a length
  double inner = 0.0, near_edge = 0.0; // the outer row carries the free edges' traction
  for (std::size_t I = 0; I < model.X.size(); ++I) {
    const double d = edge_distance(model.X[I]);
    if (d >= 2.0 * R0 - 1e-9 * h)
      inner = std::max(inner, f[I].norm());
    else if (d > 1e-9 * h)
      near_edge = std::max(near_edge, f[I].norm());
  }
  INFO("max |f| at F X: 2 R0 from the edge or more " << inner << ", between the outer row and "
                                                     << "2 R0 " << near_edge << "; |P| h "
                                                     << force_scale);
  CHECK(inner < 1e-12 * force_scale);
  CHECK(near_edge > 1e-6 * force_scale);
  // the quasi-static solve with the particles within 2 R0 of the edge prescribed at F X and the
  // others started at X reaches F X, and every quadrature point carries F and P(F)
  std::vector<char> fixed(model.X.size() * 2, 0);
  Configuration<2> c;
  c.x = model.X;
  int free = 0;
  for (std::size_t I = 0; I < model.X.size(); ++I)
    if (edge_distance(model.X[I]) < 2.0 * R0 - 1e-9 * h) {
      fixed[2 * I] = fixed[2 * I + 1] = 1;
      c.x[I] = F * model.X[I];
    } else {
      ++free;
    }
  REQUIRE(free >= 16);
  NewtonOptions opt;
  opt.force_scale = p.material.shear_modulus() * p.material.spacing;
  opt.tolerance = 1e-13;
  const NewtonResult r = newton_equilibrium<2>(*m.force, c, fixed, opt);
  REQUIRE(r.converged);
  std::vector<Vec<2>> fs;
  std::vector<Mat<2>> Fq, Pq;
  m.force->assemble(c, fs, &Fq, &Pq);
  double dF = 0.0, dP = 0.0, dx = 0.0;
  for (std::size_t q = 0; q < Fq.size(); ++q) {
    dF = std::max(dF, (Fq[q] - F).cwiseAbs().maxCoeff());
    dP = std::max(dP, (Pq[q] - P.topLeftCorner<2, 2>()).cwiseAbs().maxCoeff());
  }
  for (std::size_t I = 0; I < model.X.size(); ++I)
    dx = std::max(dx, (c.x[I] - F * model.X[I]).norm());
  INFO("max |F_q - F| = " << dF << ", max |P_q - P(F)| = " << dP << ", |P(F)| = "
                          << P.cwiseAbs().maxCoeff() << ", max |x - F X| = " << dx);
  CHECK(dF < 1e-12);
  CHECK(dP < 1e-11 * P.cwiseAbs().maxCoeff());
  CHECK(dx < 1e-12 * W);
}

TEST_CASE("Nanoplate: Newton's method converges quadratically on the cracked plate",
          "[nanoplate]") {
  NanoplateSettings p = small_plate(0.5);
  p.newton_tolerance = 1e-13;
  const NanoplateModel m = build_nanoplate(p, 12);
  const NanoplateRun run = run_nanoplate(m, p, {0.01 * p.height()});
  const std::vector<double>& r = run.steps.back().newton.residuals;
  REQUIRE(run.steps.back().newton.converged);
  const double scale = p.material.shear_modulus() * p.material.spacing;
  std::ostringstream seq;
  for (double v : r)
    seq << v / scale << " ";
  INFO("residuals / (mu a): " << seq.str());
  REQUIRE(r.size() >= 3u);
  // above round-off (1e-11 of the scale) each residual is within a modest factor of the square of
  // the previous one (relative to the scale), and the count of correct digits at least ~doubles
  int checked = 0;
  for (std::size_t k = 1; k < r.size(); ++k) {
    const double prev = r[k - 1] / scale, now = r[k] / scale;
    if (now < 1e-11 || prev > 1e-1) continue;
    CHECK(now < 50.0 * prev * prev);
    CHECK(std::log10(now) < 1.7 * std::log10(prev));
    ++checked;
  }
  CHECK(checked >= 1);
  CHECK(run.steps.back().newton.iterations <= 5);
}

TEST_CASE("Nanoplate: the l2 error against LAMMPS falls from 400 to 900 particles",
          "[nanoplate][lammps]") {
  NanoplateComparisonOptions o;
  if (!lammps_available(o.lmp)) {
    WARN("SKIPPED: " << o.lmp << " not found (scripts/install_dependencies.sh installs lammps)");
    return;
  }
  NanoplateSettings p;
  p.atoms_x = 40, p.atoms_y = 46, p.crack_fraction = 0.5, p.strain = 0.005, p.steps = 2;
  o.particles = {20, 30};
  o.stress_particles = 30;
  o.work_dir = (std::filesystem::temp_directory_path() /
                ("mfstab_nanoplate_test_" + std::to_string(::getpid())))
                   .string();
  const NanoplateComparison c = compare_nanoplate(p, o);
  std::filesystem::remove_all(o.work_dir);
  REQUIRE(c.meshfree.size() == 2u);
  const double e400 = c.meshfree[0].l2_error.back(), e900 = c.meshfree[1].l2_error.back();
  INFO("l2 error: 400 particles " << e400 << ", 900 particles " << e900);
  CHECK(e900 < e400);
  CHECK(e900 < 0.05);
  // the strain energies of both models approach MM's from below (the coarse model is softer)
  const double mm = c.mm_strain_energy.back();
  const double w400 = c.meshfree[0].run.steps.back().energy - c.meshfree[0].run.steps[0].energy;
  const double w900 = c.meshfree[1].run.steps.back().energy - c.meshfree[1].run.steps[0].energy;
  INFO("strain energy: MM " << mm << ", 400 " << w400 << ", 900 " << w900);
  CHECK(std::abs(w900 / mm - 1.0) < std::abs(w400 / mm - 1.0));
  // the stresses at the atoms were evaluated for the 900-particle model
  REQUIRE(c.last_intact == 2u); // no bond breaks at 0.5 %
  REQUIRE(c.stress_steps.size() == 1u);
  REQUIRE(c.meshfree[1].stress_at_atoms.size() == 1u);
  CHECK(c.meshfree[1].stress_at_atoms[0].size() == c.plate.x.size());
  CHECK(c.mm_stress[0].size() == c.plate.x.size());
  // the mean sigma_yy over the row at a quarter of the height (the load the row carries, which
  // equilibrium makes the same on every row): MM and the meshfree model agree to a few per cent
  double mm_yy = 0.0, pm_yy = 0.0;
  for (int i = 0; i < p.atoms_x; ++i) {
    const std::size_t a = std::size_t(p.atoms_y / 4) * p.atoms_x + i;
    mm_yy += c.mm_stress[0][a](1, 1) / p.atoms_x;
    pm_yy += c.meshfree[1].stress_at_atoms[0][a](1, 1) / p.atoms_x;
  }
  INFO("mean sigma_yy on row " << p.atoms_y / 4 << ": MM " << mm_yy << ", meshfree " << pm_yy);
  CHECK(std::abs(pm_yy / mm_yy - 1.0) < 0.05);
}

TEST_CASE("Nanoplate: the loaded plate's lowest modes are the dense eigenvalues of its tangent",
          "[nanoplate][modes]") {
  // `mfstab modes --scene nanoplate.toml`: the cracked plate in equilibrium at 1 % strain; its
  // lowest omega^2 from the finite-body solver (AD tangent, shift-invert) against the dense
  // eigenvalues of M^-1/2 K_ff M^-1/2 with the closed-form tangent
  FiniteBodyRequest request;
  request.scene = std::string(MFSTAB_SOURCE_DIR) + "/solver/scenes/nanoplate.toml";
  request.sets = {"plate.atoms_x=40", "plate.atoms_y=46", "plate.particles=10",
                  "loading.strain=0.01", "loading.steps=2"};
  const FiniteBody b = make_finite_body(request, all_scene_kinds());
  CHECK(b.loaded_strain == 0.01);
  CHECK(b.omega2_unit == "1/tau^2");
  ModesOptions o;
  o.modes = 6;
  const ModesResult<2> r = lowest_modes<2>(b.force(), b.configuration, b.density, b.fixed, o);
  CHECK(r.verdict == Verdict::stable);
  CHECK(r.zero == 0); // both rows held: no rigid mode
  const Eigen::SparseMatrix<double> K = assemble_lagrangian_tangent<2>(b.force(), b.configuration);
  std::vector<int> free;
  for (int i = 0; i < int(K.rows()); ++i)
    if (!b.fixed[i]) free.push_back(i);
  const Eigen::MatrixXd Kd(K);
  Eigen::MatrixXd A(free.size(), free.size());
  for (std::size_t i = 0; i < free.size(); ++i)
    for (std::size_t j = 0; j < free.size(); ++j)
      A(i, j) =
          Kd(free[i], free[j]) / std::sqrt(b.density * b.force().model().mass_volume[free[i] / 2] *
                                           b.density * b.force().model().mass_volume[free[j] / 2]);
  const Eigen::VectorXd dense = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues();
  for (int k = 0; k < o.modes; ++k) {
    INFO("mode " << k << ": finite body " << r.modes[k].omega2.real() << ", dense " << dense(k));
    CHECK(std::abs(r.modes[k].omega2.real() - dense(k)) <= 1e-8 * std::abs(dense(k)));
  }
}

TEST_CASE("Nanoplate: the stored energy is the potential of the internal force, also with the "
          "non-affine stabilisation",
          "[nanoplate][stabilisation]") {
  NanoplateSettings p = small_plate(0.5);
  p.kernel.stabilisation = 0.3;
  p.crack_rule = CrackRule::diffraction;
  const NanoplateModel m = build_nanoplate(p, 8);
  const InternalForce<2>& force = *m.force;
  Configuration<2> c = wavy(force.model(), 0.05);
  const std::vector<Vec<2>> f = force.assemble(c);
  double worst = 0.0, scale = 0.0;
  const double d = 1e-6;
  for (int I : {3, 17, 30, 41})
    for (int a = 0; a < 2; ++a) {
      Configuration<2> plus = c, minus = c;
      plus.x[I](a) += d, minus.x[I](a) -= d;
      const double fd = (stored_energy<2>(force, plus) - stored_energy<2>(force, minus)) / (2 * d);
      worst = std::max(worst, std::abs(fd - f[I](a)));
      scale = std::max(scale, std::abs(f[I](a)));
    }
  INFO("worst |dE/dx - f_int| " << worst << " against |f_int| up to " << scale);
  CHECK(worst <= 1e-6 * scale);
  CHECK(force.stabilisation_energy(c) > 0.0);
}
