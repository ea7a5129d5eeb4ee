// The Taylor bar's pieces in the solver: the rigid frictionless wall (an elastic block bouncing
// obliquely), the history through a run (energy balance, symmetry planes, bit-identical resume),
// and the scene's bad inputs.
#include "mfstab/arrangement.hpp"
#include "mfstab/leapfrog.hpp"
#include "mfstab/run.hpp"
#include "mfstab/surface_points.hpp"
#include "mfstab/taylor_bar_observer.hpp"
#include "mfstab/taylor_bar_scene.hpp"

#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace mfstab;

namespace {

using test::slurp;
using test::temp_dir;

// The shipped scene, coarse quarter bar, to `end` s; meshes cached in the build's temp folder.
Scene taylor(double end, const std::vector<std::string>& sets = {}) {
  Scene s = Scene::from_file(std::string(MFSTAB_SOURCE_DIR) + "/solver/scenes/taylor_bar.toml");
  s.set("run.end_time=" + std::to_string(end));
  s.set("run.vtk=false");
  s.set("run.output_every=20");
  s.set("mesh.cache=\"" +
        (std::filesystem::temp_directory_path() / "mfstab_taylor_meshes").string() + "\"");
  for (const auto& a : sets)
    s.set(a);
  return s;
}

RunResult run(Scene s, const std::string& dir, const std::atomic<bool>* stop = nullptr,
              std::function<void(double)> progress = nullptr) {
  RunOptions o;
  o.output_dir = dir;
  o.stop = stop;
  o.progress = std::move(progress);
  return run_scene(std::move(s), o, SceneKinds({taylor_bar_kind()}));
}

} // namespace

TEST_CASE("a block bouncing off the rigid wall keeps its tangential momentum and rebounds",
          "[wall]") {
  // neo-Hookean block, 4 x 4 x 4 cells of 1 mm; stiff against a soft wall (omega_wall ~ 1/10 of
  // the block's lowest frequency), so the bounce is nearly rigid.
  const double h = 1e-3, rho = 1000.0;
  ParticleModel<3> model = make_cubic_lattice(4, 4, 4, h, Integration::stress_points, false);
  for (Vec3& X : model.X)
    X(2) += 0.5 * h; // clear of the wall z = 0
  for (auto& q : model.quadrature)
    q.X(2) += 0.5 * h;
  ParticleSystem<3> sys(InternalForce<3>(model, KernelSettings{}, NeoHookean{1e8, 1e8}), rho,
                        Mat3::Identity());
  const double c = std::sqrt(3e8 / rho), omega_block = M_PI * c / (4 * h); // lowest mode ~
  RigidWall wall;
  wall.component = 2, wall.position = 0.0, wall.side = 1, wall.frequency = 0.1 * omega_block;
  sys.add_rigid_wall(wall);
  LeapfrogState s;
  s.x = sys.homogeneous_positions();
  s.v = Eigen::VectorXd::Zero(s.x.size());
  const double vx = 3.0, vz = -5.0; // m/s, oblique
  for (int I = 0; I < s.x.size() / 3; ++I)
    s.v(3 * I) = vx, s.v(3 * I + 2) = vz;
  const double dt = 0.2 / (2 * c / h * 3);
  Leapfrog lf(dt);
  lf.start(sys, s);
  auto momentum = [&](int a) {
    double p = 0.0;
    for (int I = 0; I < s.x.size() / 3; ++I)
      p += sys.mass()(3 * I + a) * s.v(3 * I + a);
    return p;
  };
  auto energy = [&] { return 0.5 * s.v.cwiseProduct(sys.mass()).dot(s.v) + sys.stored_energy(); };
  const double px0 = momentum(0), pz0 = momentum(2), E0 = energy();
  double deepest = 0.0, worst_energy = 0.0;
  bool touched = false;
  long steps = 0;
  while (steps < 200000) {
    lf.advance(sys, s);
    sys.accept_step();
    ++steps;
    for (int I = 0; I < s.x.size() / 3; ++I)
      deepest = std::max(deepest, -s.x(3 * I + 2));
    worst_energy = std::max(worst_energy, std::abs(energy() - E0) / E0);
    if (sys.wall_forces()[0] > 0) touched = true;
    if (touched && sys.wall_forces()[0] == 0.0 && momentum(2) > 0) break;
  }
  // fly on for a while: nothing holds it (no sticking)
  for (int k = 0; k < 2000; ++k)
    lf.advance(sys, s), sys.accept_step();
  INFO("steps " << steps << ", px " << momentum(0) / px0 << " of px0, pz " << momentum(2) / pz0
                << " of pz0, deepest " << deepest / h << " h, energy error " << worst_energy);
  CHECK(touched);
  CHECK(momentum(0) == Approx(px0).epsilon(1e-12)); // frictionless: no tangential impulse
  CHECK(-momentum(2) / pz0 > 0.97);                 // rebound: normal momentum reversed
  CHECK(-momentum(2) / pz0 < 1.0 + 1e-9);
  CHECK(sys.wall_forces()[0] == 0.0);
  // a block stiff against the wall meets it as a rigid mass M on the springs of its bottom layer
  // (mass m_b, stiffness m_b omega^2): stroke |v_z| / (omega sqrt(m_b / M))
  double m_b = 0.0, M = 0.0;
  for (std::size_t I = 0; I < model.X.size(); ++I) {
    M += sys.mass()(3 * I);
    if (model.X[I](2) < 0.5 * h + 1e-9) m_b += sys.mass()(3 * I);
  }
  CHECK(deepest == Approx(-vz / (wall.frequency * std::sqrt(m_b / M))).epsilon(0.03));
  CHECK(worst_energy < 1e-3);
}

TEST_CASE("the surface points' first-order shape functions reproduce every linear field",
          "[taylor]") {
  // The face radius is measured on x^h(X) = sum_J phi_J x_J, not on particles (the kernel is not
  // interpolating: a particle is not a material point). phi_J = w_J - g~_J . sum_K w_K (X_K - X)
  // must give sum_J phi_J = 1 and sum_J phi_J X_J = X, so that x^h = F X + c exactly for
  // x_J = F X_J + c, at the rim and above it, where the Shepard functions alone are biased inwards.
  const double h = 1e-3;
  ParticleModel<3> model = make_cubic_lattice(6, 6, 4, h, Integration::stress_points, false);
  const InternalForce<3> force(model, KernelSettings{}, NeoHookean{1e8, 1e8});
  const std::vector<SurfacePoint> pts = taylor_surface_points(force, 4.5 * h, 0.0, h, true);
  REQUIRE(pts.size() > 50);
  Mat3 F;
  F << 2.1, 0.3, -0.2, 0.1, 1.7, 0.4, 0.05, -0.3, 0.2;
  const Vec3 c(1e-3, -2e-3, 5e-4);
  double worst = 0.0, shepard_bias = 0.0;
  for (const SurfacePoint& p : pts) {
    double sum = 0.0;
    Vec3 X = Vec3::Zero(), x = Vec3::Zero(), xs = Vec3::Zero();
    for (std::size_t k = 0; k < p.particle.size(); ++k) {
      const Vec3& XJ = force.model().X[p.particle[k]];
      sum += p.phi[k];
      X += p.phi[k] * XJ;
      x += p.phi[k] * (F * XJ + c);
    }
    CHECK(sum == Approx(1.0).epsilon(1e-12));
    worst = std::max({worst, (X - p.X).norm() / h, (x - (F * p.X + c)).norm() / h});
    // the Shepard functions alone (phi without the gradient term) at the boundary: biased
    std::vector<Vec3> off;
    for (int J : p.particle)
      off.push_back(force.model().X[J] - p.X);
    const KernelAtPoint<3, double> k = evaluate_kernel<3, double>(
        off, WeightKind::quartic, force.support_radius(), GradientKind::shepard);
    for (std::size_t j = 0; j < off.size(); ++j)
      xs += k.w[j] * force.model().X[p.particle[j]];
    shepard_bias = std::max(shepard_bias, (xs - p.X).norm() / h);
  }
  CHECK(worst < 1e-12);
  CHECK(shepard_bias > 0.1); // what the first-order term removes
}

TEST_CASE("the coarse quarter Taylor bar: energy balance, symmetry planes, plastic flow",
          "[taylor][slow]") {
  const std::string dir = temp_dir("short");
  const RunResult r = run(taylor(1.0e-5), dir);
  REQUIRE(r.status == RunResult::Status::finished);
  const auto& t = r.summary["taylor_bar"];
  const double E0 = r.summary["energy"]["initial_J"].get<double>();
  INFO(r.summary.dump(1));
  // the quarter of the faceted bar: about a quarter of the cylinder's 239.8 J
  CHECK(E0 == Approx(239.8 / 4).epsilon(0.05));
  CHECK(r.summary["energy"]["relative_balance_error"].get<double>() < 0.01);
  CHECK(t["energy_at_end_J"]["plastic_work"].get<double>() > 0.1 * E0);
  CHECK(t["energy_at_end_J"]["kinetic"].get<double>() < 0.9 * E0);
  CHECK(t["max_equivalent_plastic_strain"].get<double>() > 0.5);
  CHECK(t["final_length_mm"].get<double>() < 32.4);
  CHECK(t["impact_face_radius_mm"].get<double>() > 3.2);
  // the rim of the face on x^h lies on the side surface the mushroom radius scans
  CHECK(t["mushroom_radius_mm"].get<double>() >= t["impact_face_radius_mm"].get<double>());
  CHECK(t["max_equivalent_plastic_strain_stress_points"].get<double>() <=
        t["max_equivalent_plastic_strain"].get<double>());
  CHECK(t["max_wall_penetration_mm"].get<double>() < 0.1 * 1.5);
  // the symmetry planes stand for the rest of the bar: the full bar's length and face radius (its
  // coarse mesh is another mesh, and the radius the position of one corner node)
  const RunResult f = run(taylor(1.0e-5, {"taylor.model=\"full\""}), temp_dir("full"));
  REQUIRE(f.status == RunResult::Status::finished);
  const auto& tf = f.summary["taylor_bar"];
  INFO("full bar: " << tf.dump());
  CHECK(tf["final_length_mm"].get<double>() ==
        Approx(t["final_length_mm"].get<double>()).epsilon(0.01));
  CHECK(tf["impact_face_radius_mm"].get<double>() ==
        Approx(t["impact_face_radius_mm"].get<double>()).epsilon(0.15)); // another mesh
}

TEST_CASE("the quarter bar with mirror particles moves as the whole bar on its unfolded mesh",
          "[taylor][mirror][slow]") {
  // The whole bar on the quarter's mesh and its three mirror images, against the quarter with
  // mirror particles at its planes: the same step (the whole bar's own estimate is larger, it
  // has the antisymmetric modes too) and the same wall; after the impact and the onset of plastic
  // flow the quarter's particles sit where the whole bar's first particles (the quarter's own
  // nodes) sit, to round-off. Without the mirror particles they do not.
  const RunSettings rs = read_run(taylor(1.0), "unused");
  nlohmann::json info;
  SceneSetup<3> quarter = setup_taylor_bar(read_taylor_bar_settings(taylor(1.0)), rs, info);
  RunSettings fixed = rs;
  fixed.dt = quarter.dt;
  SceneSetup<3> whole = setup_taylor_bar(
      read_taylor_bar_settings(taylor(1.0, {"taylor.model=\"unfolded\""})), fixed, info);
  SceneSetup<3> one_sided = setup_taylor_bar(
      read_taylor_bar_settings(taylor(1.0, {"taylor.mirror_particles=false"})), fixed, info);
  REQUIRE(whole.dt == quarter.dt);
  const std::size_t n = quarter.system->force().model().num_particles();
  REQUIRE(whole.system->force().model().num_particles() > 2 * n);
  const double h = quarter.system->force().model().spacing;
  auto advance = [&](SceneSetup<3>& st, int steps) {
    LeapfrogState x = st.initial;
    const Leapfrog lf(st.dt);
    lf.start(*st.system, x);
    for (int k = 0; k < steps; ++k) { // the run loop's step: shorter where a point is crushed
      lf.advance(*st.system, x, st.dt * std::min(1.0, st.system->smallest_stretch()));
      st.system->accept_step();
    }
    return x;
  };
  const int steps = 400;
  const LeapfrogState xq = advance(quarter, steps), xw = advance(whole, steps),
                      xo = advance(one_sided, steps);
  double worst = 0.0, one_sided_worst = 0.0, moved = 0.0;
  for (std::size_t I = 0; I < n; ++I) {
    worst = std::max(worst, (xq.x.segment<3>(3 * I) - xw.x.segment<3>(3 * I)).norm() / h);
    one_sided_worst =
        std::max(one_sided_worst, (xo.x.segment<3>(3 * I) - xw.x.segment<3>(3 * I)).norm() / h);
    moved = std::max(moved, (xq.x.segment<3>(3 * I) - quarter.initial.x.segment<3>(3 * I)).norm());
  }
  double eps_p = 0.0;
  for (std::size_t q = 0; q < quarter.system->force().model().quadrature.size(); ++q)
    eps_p = std::max(eps_p, quarter.system->equivalent_plastic_strain(q));
  INFO("t = " << xq.t << " s, largest displacement " << moved / h << " h, eps_p " << eps_p
              << ", quarter - whole " << worst << " h, one-sided - whole " << one_sided_worst
              << " h");
  CHECK(eps_p > 0.2); // the face has yielded
  CHECK(worst < 1e-9);
  CHECK(one_sided_worst > 1e-3);
  // the approximation x^h (the face radius is measured on it) with the quarter's mirror images is
  // the whole bar's at the same points: the quarter's rim and every quarter particle
  std::vector<Vec3> points;
  for (const SurfacePoint& p : taylor_surface_points(quarter.system->force(), 3.2e-3, 0.0, h, true))
    points.push_back(p.X);
  for (std::size_t I = 0; I < n; ++I)
    points.push_back(quarter.system->force().model().X[I]);
  const std::vector<SurfacePoint> pq = first_order_points(quarter.system->force(), points),
                                  pw = first_order_points(whole.system->force(), points);
  const MirrorPlanes<3>& planes = quarter.system->force().model().mirrors;
  double worst_xh = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
    worst_xh = std::max(
        worst_xh,
        (pq[i].approximation(xq.x, planes) - pw[i].approximation(xw.x, MirrorPlanes<3>{})).norm() /
            h);
  CHECK(worst_xh < 1e-9);
}

TEST_CASE("an interrupted Taylor bar resumes to bit-identical results (history in checkpoints)",
          "[taylor][slow]") {
  const std::string whole = temp_dir("whole"), part = temp_dir("part");
  // the half step of dt_safety 0.3 (wall of the same stiffness): enough steps for the progress
  // callback (every 64 steps) to stop the run halfway
  const std::vector<std::string> sets{"run.checkpoint_every=25", "run.dt_safety=0.3",
                                      "wall.omega_dt=0.5"};
  const RunResult a = run(taylor(6e-6, sets), whole);
  REQUIRE(a.status == RunResult::Status::finished);
  std::atomic<bool> stop{false};
  const RunResult b1 =
      run(taylor(6e-6, sets), part, &stop, [&](double f) { stop = stop || f > 0.5; });
  REQUIRE(b1.status == RunResult::Status::interrupted);
  stop = false;
  const RunResult b2 = run(taylor(6e-6, sets), part);
  REQUIRE(b2.status == RunResult::Status::finished);
  CHECK(slurp(whole + "/time_series.csv") == slurp(part + "/time_series.csv"));
  CHECK(a.summary["taylor_bar"] == b2.summary["taylor_bar"]);
  CHECK(a.summary["energy"] == b2.summary["energy"]);
}

TEST_CASE("Taylor bar bad inputs are refused by name", "[taylor]") {
  auto refused = [](std::vector<std::string> sets) {
    try {
      run(taylor(1e-6, sets), temp_dir("bad"));
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refused({"material.poisson_ratio=0.5"}), Catch::Contains("nu = 0.5"));
  CHECK_THAT(refused({"material.yield_stress=-400"}), Catch::Contains("sigma_y = -4e+08"));
  CHECK_THAT(refused({"wall.position=0.001"}), Catch::Contains("already penetrates"));
  CHECK_THAT(refused({"taylor.resolution=\"medium\""}), Catch::Contains("allowed are coarse"));
  // a mesh with an inverted and with a zero-volume tetrahedron
  const auto p = std::filesystem::temp_directory_path() /
                 ("mfstab_bad_tets_" + std::to_string(::getpid()) + ".msh");
  const std::string head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 1 0 0\n"
                           "3 0 1 0\n4 0 0 1\n5 0.3 0.3 ";
  std::ofstream(p) << head << "0.1\n$EndNodes\n$Elements\n2\n1 4 2 0 1 1 2 3 4\n"
                   << "2 4 2 0 1 1 3 2 5\n$EndElements\n";
  CHECK_THAT(refused({"mesh.file=\"" + p.string() + "\"", "taylor.model=\"full\""}),
             Catch::Contains("inverted element 1"));
  std::ofstream(p) << head << "0\n$EndNodes\n$Elements\n2\n1 4 2 0 1 1 2 3 4\n"
                   << "2 4 2 0 1 1 2 3 5\n$EndElements\n";
  CHECK_THAT(refused({"mesh.file=\"" + p.string() + "\"", "taylor.model=\"full\""}),
             Catch::Contains("degenerate element 1"));
  std::filesystem::remove(p);
}
