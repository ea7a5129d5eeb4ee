// The production codes' kernels (kernel_convention.hpp): each normalisation by adaptive quadrature
// and by the fixed Gauss-Legendre rule, the profiles as the codes print them, LAMMPS's spiky
// constants.
#include "mfstab/kernel_convention.hpp"
#include "mfstab/types.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mfstab;

namespace {
const double pi = std::acos(-1.0);
}

TEST_CASE("every kernel integrates to one in each dimension its code defines", "[kernel]") {
  int checked = 0;
  for (const KernelConvention& c : kernel_conventions())
    for (int d = 1; d <= 3; ++d) {
      if (!c.has_dimension(d)) {
        CHECK_THROWS_AS(c.normalisation(d), InvalidInput);
        continue;
      }
      const QuadratureResult adaptive = normalisation_integral(c, d);
      // the fixed rule: C_d s^d c_d, c_d = weight_integral (Gauss-Legendre per piece)
      const double fixed =
          c.normalisation(d) * std::pow(c.support_in_h, d) * weight_integral(c.profile, d);
      INFO(to_string(c.code) << " " << c.name_in_code << " " << d << "D: adaptive "
                             << adaptive.value - 1 << " +- " << adaptive.error_estimate
                             << ", fixed rule " << fixed - 1);
      CHECK(std::abs(adaptive.value - 1.0) < 1e-12);
      CHECK(adaptive.error_estimate < 1e-12);
      CHECK(std::abs(fixed - 1.0) < 1e-12);
      CHECK(std::abs(adaptive.value - fixed) < 1e-12);
      ++checked;
    }
  CHECK(checked == 6 * 3 + 3 + 2 * 3 + 1 + 3 + 3 + 2); // mfstab; PySPH; SPHinXsys; LAMMPS
}

TEST_CASE("the profiles are the codes' formulas in q = r/h", "[kernel]") {
  auto at = [](KernelCode code, WeightKind w, int d, double q) {
    return kernel_convention(code, w).value(d, q, 1.0);
  };
  for (double q : {0.0, 0.3, 0.9, 1.0, 1.4, 1.95}) {
    INFO("q = " << q);
    const double t = 1.0 - q / 2.0;
    const double cubic =
        q < 1.0 ? 1.0 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
    CHECK(at(KernelCode::pysph, WeightKind::cubic, 2, q) ==
          Approx(10.0 / (7.0 * pi) * cubic).margin(1e-15));
    CHECK(at(KernelCode::sphinxsys, WeightKind::cubic, 3, q) == Approx(cubic / pi).margin(1e-15));
    CHECK(at(KernelCode::pysph, WeightKind::wendland_c2, 3, q) ==
          Approx(21.0 / (16.0 * pi) * std::pow(t, 4) * (1 + 2 * q)).margin(1e-15));
    CHECK(at(KernelCode::sphinxsys, WeightKind::wendland_c2, 1, q) ==
          Approx(0.75 * std::pow(t, 4) * (1 + 2 * q)).margin(1e-15));
    CHECK(at(KernelCode::pysph, WeightKind::wendland_c4, 2, q) ==
          Approx(9.0 / (4.0 * pi) * std::pow(t, 6) * (1 + 3 * q + 35.0 / 12.0 * q * q))
              .margin(1e-15));
    CHECK(
        at(KernelCode::pysph, WeightKind::wendland_c6, 3, q) ==
        Approx(1365.0 / (512.0 * pi) * std::pow(t, 8) * (1 + 4 * q + 6.25 * q * q + 4 * q * q * q))
            .margin(1e-15));
    CHECK(at(KernelCode::pysph, WeightKind::quartic, 1, q) ==
          Approx(5.0 / 8.0 * t * t * t * (1 + 1.5 * q)).margin(1e-15));
  }
  CHECK(at(KernelCode::pysph, WeightKind::cubic, 2, 2.0) == 0.0);
}

TEST_CASE("LAMMPS's spiky kernel: 10 (h - r)^3 / (pi h^5) in 2D, zero at r = h; 45/pi in 3D's "
          "derivative",
          "[kernel]") {
  const KernelConvention& spiky = kernel_convention(KernelCode::lammps, WeightKind::spiky);
  const double h = 2.01e-3; // LAMMPS's h: the support radius
  for (double r : {0.0, 0.5e-3, 1.9e-3})
    CHECK(spiky.value(2, r, h) ==
          Approx(10.0 * std::pow(h - r, 3) / (pi * std::pow(h, 5))).epsilon(1e-14));
  CHECK(spiky.value(2, h, h) == 0.0);
  CHECK(spiky.value(3, 1.5 * h, h) == 0.0);
  // dW/dr = -(45/pi) (h - r)^2 / h^6 in 3D (the constant LAMMPS writes as a decimal), by a central
  // difference of W at r = h/2
  const double e = 1e-9, r = 0.5 * h;
  const double dW = (spiky.value(3, r + e, h) - spiky.value(3, r - e, h)) / (2 * e);
  CHECK(-dW * std::pow(h, 6) / ((h - r) * (h - r)) == Approx(45.0 / pi).epsilon(1e-6));
  CHECK_THROWS_WITH(spiky.normalisation(1), Catch::Contains("2D and 3D only"));
}

TEST_CASE("a kernel or dimension a code lacks is refused, naming what it has", "[kernel]") {
  CHECK_THROWS_WITH(kernel_convention(KernelCode::sphinxsys, WeightKind::wendland_c4),
                    Catch::Contains("cubic (KernelCubicBSpline)"));
  CHECK_THROWS_WITH(kernel_convention(KernelCode::pysph, WeightKind::wendland_c2).normalisation(1),
                    Catch::Contains("Dim 1 not supported"));
  CHECK_THROWS_WITH(kernel_convention(KernelCode::pysph, WeightKind::quartic).normalisation(2),
                    Catch::Contains("1D kernel only"));
  CHECK_THROWS_WITH(parse_enum<KernelCode>("dualsphysics", "--convention"),
                    Catch::Contains("allowed are mfstab, pysph, sphinxsys, lammps"));
}
