// Finite-body modes (the periodic spectrum against the dispersion analysis is in
// test_option_combinations.cpp, for every option),
// ARPACK against dense LAPACK, spurious zero modes of nodal integration against stress points, and
// irregular and cracked patches analysed.
#include "mfstab/dispersion.hpp"
#include "mfstab/eigenvalues.hpp"
#include "mfstab/finite_body.hpp"
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

namespace {

DiscretisationSpec spec2(KernelFrame frame, Integration integ, Arrangement arr) {
  DiscretisationSpec s;
  s.kernel.frame = frame;
  s.integration = integ;
  s.arrangement = arr;
  return s;
}

} // namespace

// The periodic finite-body spectrum against D(k) at commensurate k is checked for every option in
// test_option_combinations.cpp.

TEST_CASE("ARPACK's lowest modes equal a dense LAPACK solve") {
  const Material mat = NeoHookean{1e6, 2e6};
  for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian}) {
    const DiscretisationSpec s = spec2(frame, Integration::stress_points, Arrangement::triangles);
    const InternalForce<2> force(
        model_from_mesh(test::perturbed_mesh(12, s.spacing, 0.2, 5), s.integration, s.spacing),
        s.kernel, mat);
    Mat<2> F = plane_stretch(1.0, 1.0);
    const Configuration<2> c = homogeneous_configuration(force.model(), F);
    ModesOptions dense, arpack;
    dense.solver = ModesOptions::Solver::dense;
    arpack.solver = ModesOptions::Solver::arpack;
    dense.modes = arpack.modes = 10;
    const ModesResult<2> a = lowest_modes<2>(force, c, s.density, {}, dense);
    const ModesResult<2> b = lowest_modes<2>(force, c, s.density, {}, arpack);
    REQUIRE(b.modes.size() == 10);
    for (int j = 0; j < 10; ++j) {
      INFO(to_string(frame) << " mode " << j << ": dense " << a.modes[j].omega2 << ", ARPACK "
                            << b.modes[j].omega2);
      CHECK(std::abs(a.modes[j].omega2 - b.modes[j].omega2) < 1e-7 * a.omega0_sq * 1e3);
      // same shape up to a phase
      CHECK(std::abs(a.modes[j].shape.dot(b.modes[j].shape)) >
            0.999 - (j < 3 ? 1.0 : 0.0)); // rigid modes mix
    }
    CHECK(a.expected_rigid == 3);
    CHECK(b.zero == a.zero);
  }
}

TEST_CASE("spurious zero-energy modes: nodal integration has them, mapped stress points do not") {
  // On a periodic 10 x 10 patch (no constraints) the zero modes are exact: nodal integration's
  // gradient symbol vanishes at X, Y and M of the zone (3 wave vectors x 2 polarisations = 6), the
  // cell-centre stress points leave the checkerboard at M (2), the mapped stress points of the
  // triangulated lattice none. On the free patch the boundary lifts them, but nodal integration
  // stays much softer.
  const Material mat = PaperHyperelastic{};
  auto analyse = [&](Integration integ, Arrangement arr, bool periodic) {
    const DiscretisationSpec s = spec2(KernelFrame::lagrangian, integ, arr);
    const InternalForce<2> force(make_lattice(arr, 10, 10, s.spacing, integ, periodic), s.kernel,
                                 mat);
    ModesOptions o;
    o.modes = 16;
    o.solver = ModesOptions::Solver::arpack;
    return lowest_modes<2>(force,
                           homogeneous_configuration(force.model(), Mat<2>(Mat<2>::Identity())),
                           s.density, {}, o);
  };
  const ModesResult<2> nodal = analyse(Integration::nodal, Arrangement::centre, true);
  const ModesResult<2> centre = analyse(Integration::stress_points, Arrangement::centre, true);
  const ModesResult<2> tri = analyse(Integration::stress_points, Arrangement::triangles, true);
  INFO("spurious zero modes: nodal " << nodal.spurious_zero << ", centre " << centre.spurious_zero
                                     << ", triangles " << tri.spurious_zero);
  CHECK(nodal.expected_rigid == 2);
  CHECK(nodal.spurious_zero == 6);
  CHECK(centre.spurious_zero == 2);
  CHECK(tri.spurious_zero == 0);
  CHECK(nodal.verdict == Verdict::neutral);
  CHECK(tri.verdict == Verdict::stable);
  const ModesResult<2> free_nodal = analyse(Integration::nodal, Arrangement::centre, false);
  const ModesResult<2> free_tri =
      analyse(Integration::stress_points, Arrangement::triangles, false);
  CHECK(free_nodal.expected_rigid == 3);
  CHECK(free_nodal.zero == 3);
  CHECK(free_tri.zero == 3);
  INFO("lowest elastic omega^2 / omega0^2 on the free patch: nodal "
       << free_nodal.modes[3].omega2.real() / free_nodal.omega0_sq << ", triangles "
       << free_tri.modes[3].omega2.real() / free_tri.omega0_sq);
  CHECK(free_nodal.modes[3].omega2.real() < 0.5 * free_tri.modes[3].omega2.real());
}

TEST_CASE("an irregular patch and a cracked patch are analysed") {
  const Material mat = PaperHyperelastic{};
  const double h = 1e-3;
  KernelSettings ks;
  ModesOptions o;
  o.modes = 8;
  o.solver = ModesOptions::Solver::arpack;
  // irregular: a perturbed triangulation with mapped stress points
  const InternalForce<2> irregular(
      model_from_mesh(test::perturbed_mesh(12, h, 0.25, 9), Integration::stress_points, h), ks,
      mat);
  const ModesResult<2> a = lowest_modes<2>(
      irregular, homogeneous_configuration(irregular.model(), Mat<2>(Mat<2>::Identity())), 1000.0,
      {}, o);
  CHECK(a.verdict == Verdict::stable);
  CHECK(a.spurious_zero == 0);
  // cracked: a slit from the left edge to the centre, particles see no neighbour across it
  ParticleModel<2> m =
      make_lattice(Arrangement::triangles, 12, 12, h, Integration::stress_points, false);
  m.cracks.push_back({Vec<2>(-0.1 * h, 6.5 * h), Vec<2>(6.0 * h, 6.5 * h)});
  const InternalForce<2> cracked(m, ks, mat);
  const ModesResult<2> b = lowest_modes<2>(
      cracked, homogeneous_configuration(cracked.model(), Mat<2>(Mat<2>::Identity())), 1000.0, {},
      o);
  const InternalForce<2> intact(
      make_lattice(Arrangement::triangles, 12, 12, h, Integration::stress_points, false), ks, mat);
  const ModesResult<2> c = lowest_modes<2>(
      intact, homogeneous_configuration(intact.model(), Mat<2>(Mat<2>::Identity())), 1000.0, {}, o);
  INFO("lowest elastic omega^2: cracked " << b.modes[3].omega2.real() << ", intact "
                                          << c.modes[3].omega2.real());
  CHECK(b.verdict == Verdict::stable);
  CHECK(b.zero == 3);                                         // still one body: three rigid modes
  CHECK(b.modes[3].omega2.real() < c.modes[3].omega2.real()); // the crack softens the lowest mode
  // across the crack no stencil links particles: (5, 6) and (5, 7) see neither of each other
  const int below = 6 * 13 + 5, above = 7 * 13 + 5;
  const ReferenceStencil<2>& st = cracked.stencil(below);
  CHECK(std::find(st.particle.begin(), st.particle.end(), above) == st.particle.end());
}
