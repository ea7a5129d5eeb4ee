// point() and dispersion(): one state's verdict, and omega^2 at given wave vectors or along the
// band path.
#include "arrays.hpp"
#include "calls.hpp"

#include "mfstab/analysis_options.hpp"
#include "mfstab/band_path.hpp"
#include "mfstab/eigenvalues.hpp"
#include "mfstab/growth_rate.hpp"
#include "mfstab/method_options.hpp"
#include "mfstab/timing.hpp"

#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include <algorithm>

namespace mfstab::python {

namespace {

struct Method {
  DiscretisationSpec spec;
  Material material;
  StabilityOptions options;
};

Method read_method(const OptionSource& s, int dim) {
  return {read_discretisation(s, dim), read_material(s), read_stability_options(s)};
}

template <int dim>
py::list carried(const std::vector<CellPointState<dim>>& points, double h) {
  py::list l;
  for (const CellPointState<dim>& p : points) {
    py::dict d;
    d["kind"] = p.stress_point ? "stress point" : "particle";
    d["X_over_h"] = array(Vec<dim>(p.X / h));
    d["F"] = array<dim>(p.F);
    l.append(d);
  }
  return l;
}

/// What `mfstab point` prints and records, under the keys of its JSON record.
template <int dim>
py::dict point_result(const Method& m, const Mat<dim>& F) {
  const DiscretisationSpec& spec = m.spec;
  StateResult<dim> res, ex;
  std::vector<CellPointState<dim>> points;
  double seconds = 0.0;
  std::size_t samples = 0;
  {
    py::gil_scoped_release free;
    const auto t0 = Clock::now();
    const StateAnalyser<dim> analyser(spec, m.material, m.options);
    res = analyser.analyse(F);
    seconds = seconds_since(t0);
    samples = analyser.samples().size();
    ex = exact_state<dim>(m.material, spec.density, F, m.options.zero_tolerance);
    if (res.verdict != Verdict::degenerate) points = cell_point_states<dim>(spec, m.material, F);
  }
  py::dict d;
  d["state"] =
      py::dict(py::arg("F") = array<dim>(F), py::arg("lambda3") = dim == 2 ? 1.0 : F(2, 2));
  d["verdict"] = to_string(res.verdict);
  if (res.verdict == Verdict::degenerate) d["reason"] = res.reason;
  d["min_normalised"] = res.min_normalised;
  d["min_omega2_rad2_per_s2"] = res.min_omega2;
  d["growth_rate_per_s"] = res.growth_rate;
  d["max_omega_rad_per_s"] = res.max_omega;
  d["critical_k_rad_per_m"] = array(res.k_critical);
  d["critical_k_pi_over_h"] = array(Vec<dim>(res.k_critical * spec.spacing / M_PI));
  d["polarisation"] = array(res.polarisation);
  d["quadrature_points_carry"] = carried<dim>(points, spec.spacing);
  d["material_verdict"] = to_string(ex.verdict);
  d["material_min_Q_over_mu0"] = ex.min_normalised;
  const bool method_unstable = res.verdict == Verdict::unstable,
             material_unstable = ex.verdict == Verdict::unstable;
  d["instability_of"] = material_unstable ? "material" : method_unstable ? "method" : "none";
  d["seconds"] = seconds;
  d["wave_vectors_sampled"] = samples;
  return d;
}

/// omega^2 = mu / (rho0 V0) of D(k) (eq. 9), ascending real part, at each k; and the growth rates.
template <int dim>
py::dict dispersion_at(const StateAnalyser<dim>& analyser, const Mat<dim>& F, py::handle ks) {
  auto k = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(ks);
  if (!k || (!(k.ndim() == 2 && k.shape(1) == dim) && !(k.ndim() == 1 && k.shape(0) == dim)))
    throw InvalidInput("ks = " + py::cast<std::string>(py::repr(ks)) + ": expected an array of " +
                       std::to_string(dim) + "-vectors (rad/m), shape (m, " + std::to_string(dim) +
                       ")");
  const py::ssize_t m = k.ndim() == 1 ? 1 : k.shape(0);
  const double* kd = k.data();
  py::array_t<std::complex<double>> omega2({m, py::ssize_t(dim)});
  py::array_t<double> growth(m), kout({m, py::ssize_t(dim)});
  const bool hermitian = analyser.spec().kernel.frame == KernelFrame::lagrangian;
  for (py::ssize_t i = 0; i < m; ++i) {
    Vec<dim> kv;
    for (int a = 0; a < dim; ++a) {
      kv(a) = kd[i * dim + a];
      kout.mutable_at(i, a) = kv(a);
      if (!std::isfinite(kv(a))) throw InvalidInput("ks: entries must be finite");
    }
    std::vector<std::complex<double>> mu;
    {
      py::gil_scoped_release free;
      mu = lapack_eigenvalues(analyser.matrix(F, kv), hermitian);
    }
    for (auto& x : mu)
      x /= analyser.mass();
    std::sort(mu.begin(), mu.end(), [](auto a, auto c) { return a.real() < c.real(); });
    double g = 0.0;
    for (int a = 0; a < dim; ++a) {
      omega2.mutable_at(i, a) = mu[a];
      g = std::max(g, growth_rate(mu[a]));
    }
    growth.mutable_at(i) = g;
  }
  py::dict d;
  d["k_rad_per_m"] = kout;
  d["omega2_rad2_per_s2"] = omega2;
  d["growth_rate_per_s"] = growth;
  return d;
}

py::dict band_path_dict(const StateAnalyser<2>& analyser, const Mat<2>& F, int per_leg) {
  BandPath path;
  {
    py::gil_scoped_release free;
    path = band_path(analyser, F, per_leg);
  }
  const py::ssize_t m = path.samples.size();
  py::array_t<double> s(m), k({m, py::ssize_t(2)}), growth(m);
  py::array_t<std::complex<double>> omega2({m, py::ssize_t(2)});
  for (py::ssize_t i = 0; i < m; ++i) {
    const BandSample& b = path.samples[i];
    s.mutable_at(i) = b.s;
    k.mutable_at(i, 0) = b.k(0);
    k.mutable_at(i, 1) = b.k(1);
    omega2.mutable_at(i, 0) = b.omega2[0];
    omega2.mutable_at(i, 1) = b.omega2[1];
    growth.mutable_at(i) = b.growth;
  }
  py::dict d;
  d["s_pi_over_h"] = s;
  d["k_rad_per_m"] = k;
  d["omega2_rad2_per_s2"] = omega2;
  d["growth_rate_per_s"] = growth;
  d["ticks"] = path.ticks;
  return d;
}

struct PointArgs {
  int dim = 2;
  Method method;
  Mat<2> F2 = Mat<2>::Identity();
  Mat<3> F3 = Mat<3>::Identity();
};

PointArgs read_point_args(const OptionSource& s) {
  PointArgs a;
  a.dim = read_dimension(s);
  a.method = read_method(s, a.dim);
  if (a.dim == 3)
    a.F3 = read_state<3>(s);
  else
    a.F2 = read_state<2>(s);
  return a;
}

struct DispersionArgs {
  Method method;
  int points_per_leg = 0;
};

DispersionArgs read_dispersion_args(const OptionSource& s, int dim) {
  const Method m = read_method(s, dim);
  return {m, read_points_per_leg(s)};
}

} // namespace

void point_keywords(const OptionSource& s) {
  read_point_args(s);
}

py::dict point(const py::kwargs& kw) {
  KeywordOptions o("point", kw);
  const PointArgs a = read_point_args(o);
  o.finish();
  return a.dim == 3 ? point_result<3>(a.method, a.F3) : point_result<2>(a.method, a.F2);
}

void dispersion_keywords(const OptionSource& s) {
  read_dispersion_args(s, 2);
}

py::dict dispersion(py::handle F_in, py::object ks, const py::kwargs& kw) {
  KeywordOptions o("dispersion", kw);
  auto Fa = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(F_in);
  const int dim = Fa && Fa.ndim() == 2 && Fa.shape(0) == 3 ? 3 : 2;
  const DispersionArgs args = read_dispersion_args(o, dim);
  const Method& m = args.method;
  const int per_leg = args.points_per_leg;
  o.finish();
  if (dim == 3) {
    const Mat<3> F = matrix_from<3>(F_in, "F");
    if (ks.is_none())
      throw InvalidInput("ks: the band path G-X-M-Y-G is 2D; give the wave vectors of a 3D F");
    return dispersion_at<3>(StateAnalyser<3>(m.spec, m.material, m.options), F, ks);
  }
  const Mat<2> F = matrix_from<2>(F_in, "F");
  if (!(F.determinant() > 0.0))
    throw InvalidInput("F: det F = " + num(F.determinant()) + ", must be positive");
  const StateAnalyser<2> analyser(m.spec, m.material, m.options);
  if (!ks.is_none()) return dispersion_at<2>(analyser, F, ks);
  return band_path_dict(analyser, F, per_leg);
}

} // namespace mfstab::python
