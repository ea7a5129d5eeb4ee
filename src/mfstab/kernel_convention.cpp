#include "mfstab/kernel_convention.hpp"

#include "mfstab/types.hpp"

#include <cmath>
#include <limits>

namespace mfstab {

namespace {

const double pi = std::acos(-1.0);
const double none = std::numeric_limits<double>::quiet_NaN();

const std::string pysph_file = "pysph/base/kernels.py";
const std::string pysph_h = "smoothing length h (support 2h), h = hdx dx";
const std::string pysph_default = "no default in PySPH; hdx = 1.3 as in its solid examples";
const std::string pysph_no_1d = "PySPH's Wendland kernels refuse 1D ('Dim 1 not supported'); "
                                "its 1D Wendland functions are other functions, of which mfstab "
                                "has the C2 one: `quartic --convention pysph --dimension 1`";
const std::string sphinxsys_h = "smoothing length h (support 2h), h = h_spacing_ratio dx";
const std::string sphinxsys_default = "SPHAdaptation h_spacing_ratio = 1.3 (SPHinXsys default)";

KernelConvention mfstab_convention(WeightKind w) {
  KernelConvention c;
  c.code = KernelCode::mfstab;
  c.profile = w;
  c.name_in_code = to_string(w);
  c.source_file = "src/mfstab/weight_function.hpp";
  c.h_meaning = "the support radius R0 (h = R0, --support R0/dx)";
  c.support_in_h = 1.0;
  for (int d = 1; d <= 3; ++d)
    c.constant[d - 1] = 1.0 / weight_integral(w, d);
  c.default_h_over_dx = 2.0;
  c.default_source = "mfstab's --support default";
  return c;
}

KernelConvention code_kernel(KernelCode code, WeightKind w, const std::string& name,
                             const std::string& file, const std::string& h_meaning, double s,
                             std::array<double, 3> constant, const std::string& missing,
                             double h_over_dx, const std::string& default_source) {
  return {code, w, name, file, h_meaning, s, constant, missing, h_over_dx, default_source};
}

std::vector<KernelConvention> build_conventions() {
  using K = KernelCode;
  using W = WeightKind;
  std::vector<KernelConvention> all;
  for (WeightKind w : all_weight_kinds)
    all.push_back(mfstab_convention(w));
  const std::array<double, 3> cubic{2.0 / 3.0, 10.0 / (7.0 * pi), 1.0 / pi};
  all.push_back(code_kernel(K::pysph, W::cubic, "CubicSpline", pysph_file, pysph_h, 2.0, cubic, "",
                            1.3, pysph_default));
  all.push_back(code_kernel(K::pysph, W::wendland_c2, "WendlandQuintic", pysph_file, pysph_h, 2.0,
                            {none, 7.0 / (4.0 * pi), 21.0 / (16.0 * pi)}, pysph_no_1d, 1.3,
                            pysph_default));
  all.push_back(code_kernel(K::pysph, W::wendland_c4, "WendlandQuinticC4", pysph_file, pysph_h, 2.0,
                            {none, 9.0 / (4.0 * pi), 495.0 / (256.0 * pi)}, pysph_no_1d, 1.3,
                            pysph_default));
  all.push_back(code_kernel(K::pysph, W::wendland_c6, "WendlandQuinticC6", pysph_file, pysph_h, 2.0,
                            {none, 39.0 / (14.0 * pi), 1365.0 / (512.0 * pi)}, pysph_no_1d, 1.3,
                            pysph_default));
  all.push_back(
      code_kernel(K::pysph, W::quartic, "WendlandQuinticC2_1D", pysph_file, pysph_h, 2.0,
                  {5.0 / 8.0, none, none},
                  "PySPH's WendlandQuinticC2_1D is a 1D kernel only ('Dim 2 not supported')", 1.3,
                  pysph_default));
  all.push_back(code_kernel(K::sphinxsys, W::cubic, "KernelCubicBSpline",
                            "src/shared/kernels/kernel_cubic_B_spline.cpp", sphinxsys_h, 2.0, cubic,
                            "", 1.3, sphinxsys_default));
  all.push_back(code_kernel(K::sphinxsys, W::wendland_c2, "KernelWendlandC2",
                            "src/shared/kernels/kernel_wendland_c2.cpp", sphinxsys_h, 2.0,
                            {3.0 / 4.0, 7.0 / (4.0 * pi), 21.0 / (16.0 * pi)}, "", 1.3,
                            sphinxsys_default));
  all.push_back(code_kernel(K::lammps, W::spiky, "spiky kernel (spiky_kernel_and_derivative)",
                            "src/MACHDYN/smd_kernels.h",
                            "h = radius_i + radius_j, the support radius (input 'diameter' = h)",
                            1.0, {none, 10.0 / pi, 15.0 / pi}, "LAMMPS SMD runs in 2D and 3D only",
                            2.01, "h = 2.01 dx in LAMMPS's examples/PACKAGES/machdyn inputs"));
  return all;
}

} // namespace

bool KernelConvention::has_dimension(int dim) const {
  return dim >= 1 && dim <= 3 && !std::isnan(constant[dim - 1]);
}

double KernelConvention::normalisation(int dim) const {
  if (dim < 1 || dim > 3)
    throw InvalidInput("dimension " + std::to_string(dim) + ": allowed are 1, 2, 3");
  if (!has_dimension(dim))
    throw InvalidInput(to_string(code) + "'s " + name_in_code + " has no " + std::to_string(dim) +
                       "D form: " + missing_dimensions);
  return constant[dim - 1];
}

double KernelConvention::value(int dim, double r, double h) const {
  if (!(h > 0.0) || !(r >= 0.0))
    throw InvalidInput("kernel value at r = " + num(r) + " m, h = " + num(h) +
                       " m: needs r >= 0 and h > 0");
  return normalisation(dim) / std::pow(h, dim) * weight_value(profile, r / (support_in_h * h));
}

const std::vector<KernelConvention>& kernel_conventions() {
  static const std::vector<KernelConvention> all = build_conventions();
  return all;
}

const KernelConvention& kernel_convention(KernelCode code, WeightKind profile) {
  std::string offered;
  for (const KernelConvention& c : kernel_conventions()) {
    if (c.code != code) continue;
    if (c.profile == profile) return c;
    offered += (offered.empty() ? "" : ", ") + to_string(c.profile) + " (" + c.name_in_code + ")";
  }
  throw InvalidInput("kernel '" + to_string(profile) + "' in the " + to_string(code) +
                     " convention: " + to_string(code) + " has no such kernel; it has " + offered);
}

std::vector<double> weight_breakpoints(WeightKind profile) {
  if (profile == WeightKind::cubic) return {0.0, 0.5, 1.0};
  return {0.0, 1.0};
}

QuadratureResult normalisation_integral(const KernelConvention& kernel, int dim,
                                        const QuadratureTolerance& tolerance) {
  const double C = kernel.normalisation(dim);
  const double s = kernel.support_in_h;
  const double sphere = dim == 1 ? 2.0 : (dim == 2 ? 2.0 * pi : 4.0 * pi);
  const Integrand radial{to_string(kernel.code) + " " + kernel.name_in_code +
                             " S_d q^(d-1) W(q), " + std::to_string(dim) + "D",
                         [&](double q) {
                           return sphere * C * weight_value(kernel.profile, q / s) *
                                  std::pow(q, dim - 1);
                         }};
  std::vector<double> breaks = weight_breakpoints(kernel.profile);
  for (double& b : breaks)
    b *= s;
  return integrate_pieces(radial, breaks, tolerance);
}

} // namespace mfstab
