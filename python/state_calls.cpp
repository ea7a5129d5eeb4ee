// point() and dispersion(): one state's verdict, and omega^2 at given wave vectors or along the
// band path.
#include "arrays.hpp"
#include "calls.hpp"

#include "mfstab/analysis_options.hpp"
#include "mfstab/band_path.hpp"
#include "mfstab/eigenvalues.hpp"
#include "mfstab/growth_rate.hpp"
#include "mfstab/j2_state_analysis.hpp"
#include "mfstab/method_options.hpp"
#include "mfstab/timing.hpp"

#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>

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

// point(material="j2", ...): the committed history of a J2 state (cli/point_j2.hpp on the
// command line); j2_constants, a tuple, is read as an object.
namespace j2_keyword {
inline constexpr OptionName plastic_strain{
    "plastic_strain", {}, {}, "with material='j2': eps_p of the committed history (>= 0)"};
inline constexpr OptionName plastic_metric{
    "plastic_metric", {}, {}, "with material='j2': the committed C^p^-1, 3 x 3 (default I)"};
inline constexpr OptionName elastic_left_cauchy_green{
    "elastic_left_cauchy_green", {}, {}, "with material='j2': the history as b^e, 3 x 3"};
} // namespace j2_keyword

struct J2History {
  double eps_p = 0.0;
  std::optional<std::vector<double>> plastic_metric, elastic_b; // 9 numbers, row by row
};

Mat3 matrix9(const std::optional<std::vector<double>>& v, const char* name) {
  if (v->size() != 9) throw InvalidInput(std::string(name) + ": expected a 3 x 3 array");
  Mat3 M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      M(i, j) = (*v)[3 * i + j];
  return M;
}

/// The history at F (3D): from plastic_metric or elastic_left_cauchy_green (not both), or virgin.
J2State history_at(const J2History& in, const Mat3& F) {
  std::optional<Mat3> metric, elastic;
  if (in.plastic_metric) metric = matrix9(in.plastic_metric, "plastic_metric");
  if (in.elastic_b) elastic = matrix9(in.elastic_b, "elastic_left_cauchy_green");
  return given_j2_history(F, in.eps_p, metric, elastic, "plastic_metric",
                          "elastic_left_cauchy_green");
}

struct PointArgs {
  int dim = 2;
  bool j2 = false; // then method.material is unused: the J2 constants and history say it
  Method method;
  J2History history;
  Mat<2> F2 = Mat<2>::Identity();
  Mat<3> F3 = Mat<3>::Identity();
};

PointArgs read_point_args(const OptionSource& s) {
  PointArgs a;
  a.dim = read_dimension(s);
  a.j2 = s.choice(option::material, MaterialKind::paper) == MaterialKind::j2;
  if (a.j2)
    a.method = {read_discretisation(s, a.dim), PaperHyperelastic{}, read_stability_options(s)};
  else
    a.method = read_method(s, a.dim);
  if (a.dim == 3)
    a.F3 = read_state<3>(s);
  else
    a.F2 = read_state<2>(s);
  a.history.eps_p = s.number(j2_keyword::plastic_strain, 0.0, Interval::any());
  a.history.plastic_metric = s.numbers(j2_keyword::plastic_metric);
  a.history.elastic_b = s.numbers(j2_keyword::elastic_left_cauchy_green);
  // a history without material='j2' is refused (its defaults, as the signature shows them, pass)
  if (!a.j2 && (a.history.eps_p != 0.0 || a.history.plastic_metric || a.history.elastic_b))
    throw InvalidInput("plastic_strain, plastic_metric, elastic_left_cauchy_green with material "
                       "= '" +
                       s.text(option::material, "paper") +
                       "': a J2 state's keywords, allowed only with material='j2'");
  return a;
}

/// (E, nu, sigma_y, H) in MPa, default copper.
J2Plasticity j2_constants(const KeywordOptions& o) {
  const py::object v = o.object("j2_constants");
  std::vector<double> c{117000.0, 0.35, 400.0, 100.0};
  if (!v.is_none()) {
    try {
      c = py::cast<std::vector<double>>(v);
    } catch (const py::cast_error&) {
      c.clear();
    }
    if (c.size() != 4)
      throw InvalidInput("j2_constants = " + py::cast<std::string>(py::repr(v)) +
                         ": expected four numbers (E, nu, sigma_y, H) in MPa");
  }
  J2Plasticity m{c[0] * 1e6, c[1], c[2] * 1e6, c[3] * 1e6};
  m.validate();
  return m;
}

template <int dim>
py::dict j2_verdict(const StateResult<dim>& method, const StateResult<dim>& material) {
  py::dict d;
  d["verdict"] = to_string(method.verdict);
  d["reason"] = method.reason;
  d["growth_rate_per_s"] = method.growth_rate;
  d["min_normalised"] = method.min_normalised;
  d["critical_k_rad_per_m"] = array(method.k_critical);
  d["material_verdict"] = to_string(material.verdict);
  d["material_min_Q_over_mu0"] = material.min_normalised;
  d["instability_of"] = material.verdict == Verdict::unstable ? "material"
                        : method.verdict == Verdict::unstable ? "method"
                                                              : "none";
  return d;
}

/// Both verdicts of a J2 state (j2_state_analysis.hpp), under the keys of mfstab point's record.
template <int dim>
py::dict j2_point_result(const Method& m, const J2Plasticity& j2, const Mat<dim>& F,
                         const J2History& in) {
  const J2State h = history_at(in, embed_in_3d<dim, double>(F));
  J2StateVerdicts<dim> v;
  {
    py::gil_scoped_release free;
    v = analyse_j2_state<dim>(m.spec, j2, F, h, m.options);
  }
  py::dict d;
  d["position"] = v.pair.position();
  d["trial_yield_function_over_sigma_y"] = v.pair.yield_function;
  d["eps_p"] = h.eps_p;
  d["plastic_loading"] = j2_verdict<dim>(v.loading, v.loading_material);
  d["elastic_unloading"] = j2_verdict<dim>(v.unloading, v.unloading_material);
  return d;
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
  if (a.j2) {
    const J2Plasticity j2 = j2_constants(o);
    o.finish();
    return a.dim == 3 ? j2_point_result<3>(a.method, j2, a.F3, a.history)
                      : j2_point_result<2>(a.method, j2, a.F2, a.history);
  }
  if (!o.object("j2_constants").is_none())
    throw InvalidInput("j2_constants with material = '" + o.text(option::material, "paper") +
                       "': a J2 state's keyword, allowed only with material='j2'");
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
