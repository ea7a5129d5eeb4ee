// Atoms beside the particles and the bridging-domain coupling (issue 13; paper section 3.2,
// eq. 16-18, example 4.2): the atom system's leapfrog conserves energy to O(dt^2) (rate from
// halving dt) and momentum exactly, in 1D and 2D; weighted bonds give the gradient of the weighted
// energy; the bridging constraint (eq. 17) stays at round-off with the consistent multipliers; a
// uniform strain is an equilibrium of the coupled chain; a long wave passes with energy conserved
// to O(dt^2); on a small chain the lumped bridging domain reflects < 2 % of a high-frequency
// wave and the handshake at least five times more; the molecular region follows the full MD chain
// within 2 % of the amplitude (a resolved Gaussian); bad input is refused by name.
#include "mfstab/chain_coupling.hpp"
#include "mfstab/chain_scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace mfstab;

namespace {

// Largest |E(t) - E(0)| over [0, T] and the largest momentum change, for an atom system.
template <int dim>
void free_run(AtomSystem<dim>& sys, const Eigen::VectorXd& x0, const Eigen::VectorXd& v0, double dt,
              double T, double& energy_error, double& momentum_error) {
  Leapfrog lf(dt);
  LeapfrogState s;
  s.x = x0;
  s.v = v0;
  lf.start(sys, s);
  const double E0 = sys.energy(s.x, s.v);
  auto momentum = [&](const Eigen::VectorXd& v) {
    Vec<dim> p = Vec<dim>::Zero();
    for (int i = 0; i < v.size(); ++i)
      p(i % dim) += sys.mass()(i) * v(i);
    return p;
  };
  const Vec<dim> p0 = momentum(s.v);
  energy_error = momentum_error = 0.0;
  const long n = std::lround(T / dt);
  for (long k = 0; k < n; ++k) {
    lf.advance(sys, s);
    energy_error = std::max(energy_error, std::abs(sys.energy(s.x, s.v) - E0));
    momentum_error = std::max(momentum_error, (momentum(s.v) - p0).norm());
  }
}

ChainSettings small_chain(ChainModelKind kind) {
  ChainSettings s;
  s.kind = kind;
  s.material = chain_cauchy_born_material(s.potential);
  s.full_atoms = 601;
  s.atoms = 301;
  s.particles = 40;
  s.spacing = 10.0;
  s.overlap = 10.0;
  s.wave.centre = 100.0;
  s.wave.width = 15.0;
  s.wave.cut = 60.0;
  s.wave.modulation = 0.1;
  return s;
}

} // namespace

TEST_CASE("Atoms: a free LJ chain conserves energy to O(dt^2) and momentum exactly", "[bridging]") {
  const LennardJones lj;
  const double r0 = lj.equilibrium_distance();
  const int n = 40;
  std::vector<Vec<1>> X(n);
  for (int a = 0; a < n; ++a)
    X[a](0) = a * r0;
  AtomSystem<1> sys(lj, X, find_bonds<1>(X, PeriodicBox<1>{}, lj.cutoff),
                    std::vector<double>(n, 1.0));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd x0 = sys.reference_positions(), v0(n);
  for (int a = 0; a < n; ++a) {
    x0(a) += 0.03 * U(rng);
    v0(a) = 0.3 * U(rng);
  }
  double e1, p1, e2, p2, e3, p3;
  free_run(sys, x0, v0, 0.01, 4.0, e1, p1);
  free_run(sys, x0, v0, 0.005, 4.0, e2, p2);
  free_run(sys, x0, v0, 0.0025, 4.0, e3, p3);
  INFO("energy errors " << e1 << " " << e2 << " " << e3 << ", momentum " << p1 << " " << p2);
  CHECK(e1 / e2 == Approx(4.0).epsilon(0.15));
  CHECK(e2 / e3 == Approx(4.0).epsilon(0.15));
  CHECK(std::max({p1, p2, p3}) < 1e-12);
}

TEST_CASE("Atoms: a free 2D triangular patch conserves energy to O(dt^2), momentum exactly",
          "[bridging]") {
  const LennardJones lj;
  const double a = lj.equilibrium_distance();
  std::vector<Vec<2>> X;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i)
      X.push_back(Vec<2>((i + 0.5 * j) * a, 0.5 * std::sqrt(3.0) * j * a));
  AtomSystem<2> sys(lj, X, find_bonds<2>(X, PeriodicBox<2>{}, lj.cutoff),
                    std::vector<double>(X.size(), 1.0));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd x0 = sys.reference_positions(), v0(x0.size());
  for (int i = 0; i < x0.size(); ++i) {
    x0(i) += 0.02 * U(rng);
    v0(i) = 0.2 * U(rng);
  }
  double e1, p1, e2, p2;
  free_run(sys, x0, v0, 0.005, 2.0, e1, p1);
  free_run(sys, x0, v0, 0.0025, 2.0, e2, p2);
  INFO("energy errors " << e1 << " " << e2 << ", momentum " << p1 << " " << p2);
  CHECK(e1 / e2 == Approx(4.0).epsilon(0.2));
  CHECK(std::max(p1, p2) < 1e-12);
}

TEST_CASE("Atoms: weighted bonds give the gradient of the weighted energy", "[bridging]") {
  const LennardJones lj;
  std::vector<Vec<1>> x{Vec<1>(0.0), Vec<1>(1.1), Vec<1>(2.3), Vec<1>(3.35)};
  std::vector<Bond<1>> bonds = find_bonds<1>(x, PeriodicBox<1>{}, lj.cutoff);
  REQUIRE(bonds.size() == 3);
  for (std::size_t b = 0; b < bonds.size(); ++b)
    bonds[b].weight = 0.2 + 0.3 * b;
  const Mat<1> I1 = Mat<1>::Identity();
  PairOutputs<1> out;
  const double E = pair_energy(lj, bonds, x, I1, &out);
  double expected = 0.0, atom_sum = 0.0;
  for (const Bond<1>& b : bonds)
    expected += b.weight * lj.energy(std::abs(x[b.j](0) - x[b.i](0)));
  for (double e : out.atom_energy)
    atom_sum += e;
  CHECK(E == Approx(expected).epsilon(1e-14));
  CHECK(atom_sum == Approx(E).epsilon(1e-14));
  for (int i = 0; i < 4; ++i) {
    const double h = 1e-6;
    auto xp = x, xm = x;
    xp[i](0) += h;
    xm[i](0) -= h;
    const double fd = -(pair_energy(lj, bonds, xp, I1) - pair_energy(lj, bonds, xm, I1)) / (2 * h);
    CHECK(out.force[i](0) == Approx(fd).epsilon(1e-7));
  }
}

TEST_CASE("Bridging: eq. 17 stays at round-off with consistent multipliers; lumped drifts, the "
          "displacement-level correction reduces it",
          "[bridging]") {
  auto run = [](MultiplierMatrix m, bool displacement) {
    ChainSettings s = small_chain(ChainModelKind::bridging);
    s.coupling.matrix = m;
    s.coupling.displacement_correction = displacement;
    ChainModel model(s);
    Leapfrog lf(0.02);
    LeapfrogState st = model.initial_state();
    lf.start(model.system(), st);
    double worst = 0.0;
    for (int n = 0; n < 2000; ++n) {
      lf.advance(model.system(), st);
      worst = std::max(worst, model.constraint_residual(st.x));
    }
    return worst;
  };
  const double consistent = run(MultiplierMatrix::consistent, false);
  const double lumped = run(MultiplierMatrix::lumped, false);
  const double lumped_corrected = run(MultiplierMatrix::lumped, true);
  INFO("max |g|: consistent " << consistent << ", lumped " << lumped << ", lumped + displacement "
                              << lumped_corrected << " (amplitude 0.015)");
  CHECK(consistent < 1e-11);
  CHECK(lumped > 1e-6);
  CHECK(lumped_corrected < 0.7 * lumped);
}

namespace {
// Largest velocity over 500 steps from a uniform strain, relative to the velocity c strain of a
// wave carrying that strain.
double uniform_strain_motion(ChainModel& model, double strain) {
  LeapfrogState st = model.uniform_strain_state(strain);
  Leapfrog lf(0.02);
  lf.start(model.system(), st);
  double vmax = 0.0;
  for (int n = 0; n < 500; ++n) {
    lf.advance(model.system(), st);
    vmax = std::max(vmax, st.v.cwiseAbs().maxCoeff());
  }
  return vmax / (model.wave_speed() * strain);
}
} // namespace

TEST_CASE("Bridging: a uniform strain satisfies eq. 17 and is an equilibrium up to the blended "
          "quadrature; the handshake's is exact",
          "[bridging]") {
  const double strain = 1e-3; // the Cauchy-Born chain equals the atoms at any uniform strain
  // eq. 17 under a uniform strain: exact with the linear functions, violated by Shepard's
  for (ConstraintFunctions f : {ConstraintFunctions::linear, ConstraintFunctions::shepard}) {
    ChainSettings s = small_chain(ChainModelKind::bridging);
    s.functions = f;
    ChainModel model(s);
    const double g = model.constraint_residual(model.uniform_strain_state(strain).x);
    INFO(to_string(f) << " functions: |g| = " << g << " for u = " << strain << " X");
    if (f == ConstraintFunctions::linear)
      CHECK(g < 1e-12);
    else
      CHECK(g > 1e-3 * strain * s.spacing);
  }
  // Out-of-balance motion of the coupled chain held at both ends. Nodal integration: the
  // continuum alone passes this patch test, what is left is the mismatch between the atoms'
  // bond sums and the continuum's quadrature of the weighted energies, which shrinks as the
  // overlap widens. (With stress points the free chain itself fails it next to its end by ~3 %.)
  double previous = 1.0;
  for (double overlap : {5.0, 10.0, 20.0}) {
    ChainSettings s = small_chain(ChainModelKind::bridging);
    s.coupling.matrix = MultiplierMatrix::consistent;
    s.integration = Integration::nodal;
    s.fixed_ends = true;
    s.overlap = overlap;
    s.wave.centre = 40.0;
    s.wave.cut = 20.0;
    ChainModel model(s);
    const double motion = uniform_strain_motion(model, strain);
    INFO("overlap " << overlap << " h: largest velocity / (c strain) = " << motion);
    CHECK(motion < 0.03);
    CHECK(motion < 0.8 * previous);
    previous = motion;
  }
  {
    ChainSettings s = small_chain(ChainModelKind::full_md);
    s.fixed_ends = true;
    ChainModel model(s);
    const double motion = uniform_strain_motion(model, strain);
    INFO("full MD chain: " << motion);
    CHECK(motion < 1e-6); // round-off of positions ~ 600 r0
  }
  {
    ChainSettings s = small_chain(ChainModelKind::handshake);
    s.fixed_ends = true;
    ChainModel model(s);
    const double motion = uniform_strain_motion(model, strain);
    INFO("handshake (exactly integrated elements, half weights): " << motion);
    CHECK(motion < 1e-6);
  }
}

TEST_CASE("Bridging: a long wave passes with the energy conserved to O(dt^2) (consistent "
          "multipliers)",
          "[bridging]") {
  auto run = [](double dt, double& reflected) {
    ChainSettings s = small_chain(ChainModelKind::bridging);
    s.coupling.matrix = MultiplierMatrix::consistent;
    s.wave.modulation = 0.0; // the Gaussian alone: wavelengths >> h
    s.wave.width = 30.0;
    s.wave.cut = 90.0;
    s.wave.centre = 100.0;
    ChainModel model(s);
    Leapfrog lf(dt);
    LeapfrogState st = model.initial_state();
    lf.start(model.system(), st);
    const double E0 = model.energies(st.x, st.v).total();
    double worst = 0.0;
    const long n = std::lround(40.0 / dt); // the pulse crosses the overlap into the continuum
    for (long k = 0; k < n; ++k) {
      lf.advance(model.system(), st);
      worst = std::max(worst, std::abs(model.energies(st.x, st.v).total() - E0));
    }
    reflected = model.energies(st.x, st.v).molecular / E0;
    return worst / E0;
  };
  double r1, r2;
  const double e1 = run(0.04, r1), e2 = run(0.02, r2);
  INFO("relative energy errors " << e1 << " (dt 0.04), " << e2 << " (dt 0.02); left in the "
                                 << "molecular region " << r1 << ", " << r2);
  CHECK(e1 / e2 == Approx(4.0).epsilon(0.2));
  CHECK(e1 < 1e-3);
  CHECK(r2 < 0.01); // the long wave passes
}

TEST_CASE("Bridging: on a small chain the lumped bridging domain reflects under 2 % of a "
          "high-frequency wave, the handshake at least five times more",
          "[bridging]") {
  auto reflected = [](ChainModelKind kind, MultiplierMatrix m, double& transmitted) {
    ChainSettings s = small_chain(kind);
    s.coupling.matrix = m;
    ChainModel model(s);
    Leapfrog lf(0.02);
    LeapfrogState st = model.initial_state();
    lf.start(model.system(), st);
    const double E0 = model.energies(st.x, st.v).total();
    for (int k = 0; k < 2500; ++k) // 50 tau: the pulse has left the molecular region
      lf.advance(model.system(), st);
    const ChainEnergies E = model.energies(st.x, st.v);
    transmitted = E.continuum / E0;
    return E.molecular / E0;
  };
  double tf, tl, tc, th;
  const double full = reflected(ChainModelKind::full_md, MultiplierMatrix::lumped, tf);
  const double lumped = reflected(ChainModelKind::bridging, MultiplierMatrix::lumped, tl);
  const double consistent = reflected(ChainModelKind::bridging, MultiplierMatrix::consistent, tc);
  const double handshake = reflected(ChainModelKind::handshake, MultiplierMatrix::lumped, th);
  INFO("left in the molecular region: full MD " << full << ", bridging lumped " << lumped
                                                << ", consistent " << consistent << ", handshake "
                                                << handshake);
  INFO("carried into the continuum: full MD " << tf << ", bridging lumped " << tl << ", consistent "
                                              << tc << ", handshake " << th);
  CHECK(full < 1e-3);
  CHECK(lumped < 0.02);
  CHECK(handshake > 5.0 * lumped);
  CHECK(tl > 0.05); // the low-frequency part passes
}

TEST_CASE("Bridging: bad input is refused by name", "[bridging]") {
  auto refuses = [](ChainSettings s, const std::string& word) {
    try {
      ChainModel m(std::move(s));
    } catch (const InvalidInput& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(word) != std::string::npos);
      return true;
    }
    return false;
  };
  ChainSettings s = small_chain(ChainModelKind::bridging);
  s.overlap = 0.5;
  CHECK(refuses(s, "overlap = 0.5"));
  s = small_chain(ChainModelKind::bridging);
  s.md_weight = {1.0, 0.2};
  CHECK(refuses(s, "partition of unity"));
  s = small_chain(ChainModelKind::bridging);
  s.particles = 8; // spans 7 h < the overlap
  CHECK(refuses(s, "covered"));
  s = small_chain(ChainModelKind::bridging);
  s.wave.centre = 180.0;
  CHECK(refuses(s, "molecular domain"));
}

TEST_CASE("Bridging: the molecular region follows the full MD chain within 2 % of the amplitude "
          "(run_chain against a reference)",
          "[bridging]") {
  // the scene's wave, shortened: a Gaussian of 4 h (resolved by the continuum) and its modulation
  auto settings = [](ChainModelKind kind) {
    ChainSettings c = small_chain(kind);
    c.atoms = 401;
    c.full_atoms = 801;
    c.wave.width = 40.0;
    c.wave.cut = 120.0;
    c.wave.centre = 150.0;
    c.wave.modulation = 0.05;
    return c;
  };
  const ChainSettings s = settings(ChainModelKind::bridging);
  ChainModel coupled(s), full(settings(ChainModelKind::full_md));
  ChainRunSettings rs;
  rs.sample_every = 25;
  const ChainRunRecord r = run_chain(coupled, rs, &full);
  INFO("t_m = " << r.measure_time << " tau: reflected " << r.reflected << ", transmitted "
                << r.transmitted << ", absorbed " << r.absorbed << ", max deviation "
                << r.max_deviation / s.wave.amplitude << " A");
  CHECK(r.max_deviation < 0.02 * s.wave.amplitude);
  CHECK(r.reflected < 0.02);
  CHECK(r.reflected + r.transmitted + r.held + r.absorbed == Approx(1.0).epsilon(1e-12));
}
