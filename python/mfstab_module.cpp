// The Python module mfstab: the libraries (analysis, solver, diagnostics, applications) called
// from Python with the CLI's options as keyword arguments (a dash becomes an underscore:
// --k-samples is k_samples; moduli in MPa, rotation in degrees, as on the command line), NumPy
// arrays in and out.
//
//   import mfstab
//   mfstab.point(kernel="eulerian", lambda1=1.1, lambda2=1.0)["verdict"]       # 'unstable'
//   m = mfstab.map(kernel="eulerian", lambda1="0.5:3:41", lambda2="0.5:3:41")  # arrays (n2, n1)
//   d = mfstab.dispersion([[1.2, 0], [0, 1]], [[1000.0, 0.0]])                 # omega^2 at k
//
// Errors: the library's InvalidInput is a ValueError carrying its message (which names the value
// and what is allowed); an unknown keyword is a ValueError naming it and the nearest known one;
// DegenerateDiscretisation is mfstab.DegenerateDiscretisation (a RuntimeError).
#include "version.hpp" // the program's (cli/version.hpp.in): version and git revision

#include "mfstab/all_scene_kinds.hpp"
#include "mfstab/band_path.hpp"
#include "mfstab/dispersion.hpp"
#include "mfstab/eigenvalues.hpp"
#include "mfstab/finite_body.hpp"
#include "mfstab/finite_body_problem.hpp"
#include "mfstab/finite_element_mapping.hpp"
#include "mfstab/growth_rate.hpp"
#include "mfstab/in_run_audit.hpp"
#include "mfstab/input_checks.hpp"
#include "mfstab/io/gmsh_reader.hpp"
#include "mfstab/map_job.hpp"
#include "mfstab/mode_output.hpp"
#include "mfstab/stability.hpp"
#include "mfstab/stability_map.hpp"
#include "mfstab/timing.hpp"

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace py = pybind11;
using namespace mfstab;

namespace {

/// The keyword arguments of one call, read by name; what no reader asked for is refused.
class Options {
public:
  Options(std::string function, const py::kwargs& kw) : function_(std::move(function)) {
    for (auto item : kw)
      given_[py::cast<std::string>(item.first)] = py::reinterpret_borrow<py::object>(item.second);
  }

  bool has(const std::string& name) {
    known_.insert(name);
    return given_.count(name) != 0;
  }
  py::object object(const std::string& name) {
    known_.insert(name);
    used_.insert(name);
    auto it = given_.find(name);
    return it == given_.end() ? py::none() : it->second;
  }
  template <class T>
  T get(const std::string& name, T fallback, const char* expected) {
    py::object o = object(name);
    if (o.is_none()) return fallback;
    try {
      if constexpr (std::is_same_v<T, std::string>) {
        if (!py::isinstance<py::str>(o)) throw py::cast_error();
      } else if constexpr (std::is_same_v<T, bool>) {
        if (!py::isinstance<py::bool_>(o)) throw py::cast_error();
      } else if constexpr (std::is_integral_v<T>) {
        if (py::isinstance<py::bool_>(o) || !py::isinstance<py::int_>(o)) throw py::cast_error();
      }
      return py::cast<T>(o);
    } catch (const py::cast_error&) {
      throw InvalidInput(name + " = " + py::cast<std::string>(py::repr(o)) + ": expected " +
                         expected);
    }
  }
  double number(const std::string& name, double fallback) {
    return get<double>(name, fallback, "a number");
  }
  std::string text(const std::string& name, const std::string& fallback) {
    return get<std::string>(name, fallback, "a string");
  }

  /// Throws InvalidInput naming the first keyword no reader asked for, and the nearest known one.
  void finish() const {
    for (const auto& [name, value] : given_) {
      if (used_.count(name)) continue;
      std::vector<std::string> known(known_.begin(), known_.end());
      py::list near =
          py::module_::import("difflib").attr("get_close_matches")(name, py::cast(known), 1, 0.6);
      std::string hint =
          near.empty() ? "" : " (did you mean '" + py::cast<std::string>(near[0]) + "'?)";
      throw InvalidInput(function_ + ": unknown option '" + name + "'" + hint);
    }
  }

private:
  std::string function_;
  std::map<std::string, py::object> given_;
  std::set<std::string> known_, used_;
};

// --- the CLI's option groups (cli/options.hpp), defaults from the library's own structs ---------

DiscretisationSpec discretisation(Options& o, int dim) {
  const DiscretisationSpec d;
  DiscretisationSpec s;
  s.dim = dim;
  s.kernel.frame = kernel_frame_from_string(o.text("kernel", to_string(d.kernel.frame)));
  s.integration = integration_from_string(o.text("integration", to_string(d.integration)));
  s.arrangement = arrangement_from_string(o.text("arrangement", to_string(d.arrangement)));
  s.kernel.weight = weight_kind_from_string(o.text("weight", to_string(d.kernel.weight)));
  s.kernel.support_ratio = o.number("support", d.kernel.support_ratio);
  s.kernel.gradient = gradient_kind_from_string(o.text("gradient", to_string(d.kernel.gradient)));
  s.kernel.eulerian_support = eulerian_support_from_string(
      o.text("eulerian_support", to_string(d.kernel.eulerian_support)));
  s.kernel.stabilisation = o.number("stabilisation", d.kernel.stabilisation);
  s.spacing = o.number("spacing", d.spacing);
  s.density = o.number("density", d.density);
  s.validate();
  return s;
}

/// --material, --mu and --lame-lambda (MPa).
Material material(Options& o) {
  return make_material(o.text("material", "paper"), o.number("mu", 1.0) * 1e6,
                       o.number("lame_lambda", 1.0) * 1e6);
}

StabilityOptions analysis(Options& o) {
  const StabilityOptions d;
  StabilityOptions s;
  s.k_samples = o.get<int>("k_samples", d.k_samples, "an integer");
  s.zero_tolerance = o.number("zero_tolerance", d.zero_tolerance);
  s.imag_tolerance = o.number("imag_tolerance", d.imag_tolerance);
  s.refine = !o.get<bool>("no_refine", false, "True or False");
  s.fast_path = !o.get<bool>("general_path", false, "True or False");
  s.validate();
  return s;
}

/// rotation in degrees (as --rotation), checked, in radians.
double rotation(Options& o) {
  const double deg = o.number("rotation", 0.0);
  if (!std::isfinite(deg) || std::abs(deg) > 360.0)
    throw InvalidInput("rotation = " + num(deg) + " degrees: allowed -360 to 360");
  return deg * M_PI / 180.0;
}

int dimension(Options& o) {
  const int dim = o.get<int>("dimension", 2, "an integer");
  if (dim != 2 && dim != 3)
    throw InvalidInput("dimension = " + std::to_string(dim) + ": allowed 2, 3");
  return dim;
}

template <int dim>
Mat<dim> matrix_from(py::handle h, const std::string& name) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 2 || a.shape(0) != dim || a.shape(1) != dim)
    throw InvalidInput(name + " = " + py::cast<std::string>(py::repr(h)) + ": expected a " +
                       std::to_string(dim) + " x " + std::to_string(dim) + " array");
  Mat<dim> M;
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j) {
      M(i, j) = a.at(i, j);
      if (!std::isfinite(M(i, j))) throw InvalidInput(name + ": entries must be finite");
    }
  return M;
}

/// The state of `point`: F (an array) or lambda1, lambda2, shear, rotation (and lambda3 in 3D).
template <int dim>
Mat<dim> state(Options& o) {
  const bool has_F = o.has("F");
  const double l1 = o.number("lambda1", 1.0), l2 = o.number("lambda2", 1.0),
               l3 = o.number("lambda3", 1.0), g = o.number("shear", 0.0);
  const double theta = rotation(o);
  Mat<dim> F = Mat<dim>::Identity();
  if (has_F) {
    F = matrix_from<dim>(o.object("F"), "F");
  } else {
    F.template topLeftCorner<2, 2>() =
        plane_state(require_stretch(l1, "lambda1"), require_stretch(l2, "lambda2"),
                    require_shear(g, "shear"), theta);
    if constexpr (dim == 3) F(2, 2) = require_stretch(l3, "lambda3");
  }
  if constexpr (dim == 2)
    if (l3 != 1.0)
      throw InvalidInput("lambda3 = " + num(l3) +
                         " with a 2D analysis: plane strain has lambda3 = 1 (use dimension=3)");
  if (!(F.determinant() > 0.0))
    throw InvalidInput("F: det F = " + num(F.determinant()) + ", must be positive");
  return F;
}

/// A grid axis: "lo:hi:n" (as on the command line) or a (lo, hi, n) tuple.
std::string range_text(Options& o, const std::string& name, const std::string& fallback) {
  py::object v = o.object(name);
  if (v.is_none()) return fallback;
  if (py::isinstance<py::str>(v)) return py::cast<std::string>(v);
  if (py::isinstance<py::sequence>(v) && py::len(v) == 3) {
    py::sequence s = py::reinterpret_borrow<py::sequence>(v);
    try {
      std::ostringstream t;
      t.precision(17);
      t << py::cast<double>(s[0]) << ':' << py::cast<double>(s[1]) << ':' << py::cast<int>(s[2]);
      return t.str();
    } catch (const py::cast_error&) {
    }
  }
  throw InvalidInput(name + " = " + py::cast<std::string>(py::repr(v)) +
                     ": expected 'lo:hi:n' or (lo, hi, n)");
}

/// The grid of map and exact (MapGridOptions::to_request of the CLI).
MapRequest grid(Options& o) {
  MapRequest r;
  r.axes = map_axes_from_string(o.text("axes", "lambda1:lambda2"));
  r.lambda1 = GridRange::parse(range_text(o, "lambda1", "0.5:3:51"), "lambda1");
  if (r.axes == MapAxes::stretches) {
    r.lambda2 = GridRange::parse(range_text(o, "lambda2", "0.5:3:51"), "lambda2");
    o.has("gamma");
  } else {
    r.lambda2 = GridRange::parse(range_text(o, "gamma", "-0.5:0.5:51"), "gamma", false);
    r.fixed_lambda2 = require_stretch(o.number("lambda2", 1.0), "lambda2");
  }
  r.rotation = rotation(o);
  r.lambda3 = require_stretch(o.number("lambda3", 1.0), "lambda3");
  r.boundary_tolerance =
      require_in(o.number("boundary_tolerance", 1e-3), 1e-15, 1.0, "boundary_tolerance");
  r.threads = o.get<int>("threads", 0, "an integer");
  r.locate_boundary = !o.get<bool>("no_boundary", false, "True or False");
  r.validate();
  return r;
}

// --- results as Python objects ------------------------------------------------------------------

template <int dim>
py::array_t<double> array(const Mat<dim>& M) {
  py::array_t<double> a({dim, dim});
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j)
      a.mutable_at(i, j) = M(i, j);
  return a;
}

template <class V>
py::array_t<typename V::Scalar> array(const V& v) {
  py::array_t<typename V::Scalar> a(v.size());
  for (int i = 0; i < v.size(); ++i)
    a.mutable_at(i) = v(i);
  return a;
}

py::object from_json(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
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
py::dict point_result(const DiscretisationSpec& spec, const Material& mat,
                      const StabilityOptions& options, const Mat<dim>& F) {
  StateResult<dim> res, ex;
  std::vector<CellPointState<dim>> points;
  double seconds = 0.0;
  std::size_t samples = 0;
  {
    py::gil_scoped_release free;
    const auto t0 = Clock::now();
    const StateAnalyser<dim> analyser(spec, mat, options);
    res = analyser.analyse(F);
    seconds = seconds_since(t0);
    samples = analyser.samples().size();
    ex = exact_state<dim>(mat, spec.density, F, options.zero_tolerance);
    if (res.verdict != Verdict::degenerate) points = cell_point_states<dim>(spec, mat, F);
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

py::dict point(const py::kwargs& kw) {
  Options o("point", kw);
  const int dim = dimension(o);
  const DiscretisationSpec spec = discretisation(o, dim);
  const Material mat = material(o);
  const StabilityOptions options = analysis(o);
  if (dim == 3) {
    const Mat<3> F = state<3>(o);
    o.finish();
    return point_result<3>(spec, mat, options, F);
  }
  const Mat<2> F = state<2>(o);
  o.finish();
  return point_result<2>(spec, mat, options, F);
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

py::dict dispersion(py::handle F_in, py::object ks, const py::kwargs& kw) {
  Options o("dispersion", kw);
  auto Fa = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(F_in);
  const int dim = Fa && Fa.ndim() == 2 && Fa.shape(0) == 3 ? 3 : 2;
  const DiscretisationSpec spec = discretisation(o, dim);
  const Material mat = material(o);
  const StabilityOptions options = analysis(o);
  const int per_leg = o.get<int>("points_per_leg", 60, "an integer");
  o.finish();
  if (dim == 3) {
    const Mat<3> F = matrix_from<3>(F_in, "F");
    if (ks.is_none())
      throw InvalidInput("ks: the band path G-X-M-Y-G is 2D; give the wave vectors of a 3D F");
    return dispersion_at<3>(StateAnalyser<3>(spec, mat, options), F, ks);
  }
  const Mat<2> F = matrix_from<2>(F_in, "F");
  if (!(F.determinant() > 0.0))
    throw InvalidInput("F: det F = " + num(F.determinant()) + ", must be positive");
  const StateAnalyser<2> analyser(spec, mat, options);
  if (!ks.is_none()) return dispersion_at<2>(analyser, F, ks);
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

/// The states of a map as arrays of shape (n2, n1), its boundary as segments (m, 2, 2).
py::dict map_arrays(const StabilityMap& map) {
  const MapRequest& r = map.request;
  const py::ssize_t n1 = r.lambda1.n, n2 = r.lambda2.n;
  py::array_t<double> a1(n1), a2(n2), min_omega2({n2, n1}), growth({n2, n1}), norm({n2, n1}),
      max_omega({n2, n1}), k({n2, n1, py::ssize_t(2)});
  py::array_t<std::complex<double>> pol({n2, n1, py::ssize_t(2)});
  py::array_t<int> code({n2, n1});
  py::list verdict, reason;
  for (py::ssize_t i = 0; i < n1; ++i)
    a1.mutable_at(i) = r.lambda1.value(i);
  for (py::ssize_t j = 0; j < n2; ++j) {
    a2.mutable_at(j) = r.lambda2.value(j);
    py::list vrow, rrow;
    for (py::ssize_t i = 0; i < n1; ++i) {
      const StateResult<2>& s = map.at(i, j);
      vrow.append(to_string(s.verdict));
      rrow.append(s.reason);
      code.mutable_at(j, i) = static_cast<int>(s.verdict);
      min_omega2.mutable_at(j, i) = s.min_omega2;
      growth.mutable_at(j, i) = s.growth_rate;
      norm.mutable_at(j, i) = s.min_normalised;
      max_omega.mutable_at(j, i) = s.max_omega;
      for (int a = 0; a < 2; ++a) {
        k.mutable_at(j, i, a) = s.k_critical(a);
        pol.mutable_at(j, i, a) = s.polarisation(a);
      }
    }
    verdict.append(vrow);
    reason.append(rrow);
  }
  py::array_t<double> seg({py::ssize_t(map.boundary.size()), py::ssize_t(2), py::ssize_t(2)});
  for (std::size_t b = 0; b < map.boundary.size(); ++b)
    for (int a = 0; a < 2; ++a) {
      seg.mutable_at(b, 0, a) = map.boundary[b].a(a);
      seg.mutable_at(b, 1, a) = map.boundary[b].b(a);
    }
  py::module_ np = py::module_::import("numpy");
  py::dict d;
  d["axes"] = py::make_tuple(r.axis_name(0), r.axis_name(1));
  d[py::str(r.axis_name(0))] = a1;
  d[py::str(r.axis_name(1))] = a2;
  if (r.axes == MapAxes::stretch_shear) d["lambda2"] = r.fixed_lambda2;
  d["verdict"] = np.attr("array")(verdict);
  d["verdict_code"] = code;
  d["verdict_codes"] = py::make_tuple("stable", "neutral", "unstable", "degenerate");
  d["reason"] = np.attr("array")(reason, "object");
  d["min_omega2"] = min_omega2;
  d["growth_rate"] = growth;
  d["k_critical"] = k;
  d["min_normalised"] = norm;
  d["max_omega"] = max_omega;
  d["polarisation"] = pol;
  d["boundary"] = seg;
  d["counts"] = py::dict(py::arg("stable") = map.count(Verdict::stable),
                         py::arg("neutral") = map.count(Verdict::neutral),
                         py::arg("unstable") = map.count(Verdict::unstable),
                         py::arg("degenerate") = map.count(Verdict::degenerate));
  return d;
}

py::dict method_units() {
  return py::dict(py::arg("min_omega2") = "rad^2/s^2: min over k of Re(mu)/(rho0 V0)",
                  py::arg("growth_rate") = "1/s: max Im(omega) over k (0 unless unstable)",
                  py::arg("k_critical") = "rad/m: fastest-growing k, or the minimiser of "
                                          "Re(mu)/(mu0 V0 |k|^2)",
                  py::arg("min_normalised") = "1: min over k of Re(mu)/(mu0 V0 |k|^2)",
                  py::arg("max_omega") = "rad/s: max |omega| over the sampled zone",
                  py::arg("polarisation") = "1: unit eigenvector at k_critical",
                  py::arg("verdict_code") = "0 stable, 1 neutral, 2 unstable, 3 degenerate");
}

py::dict map(const py::kwargs& kw) {
  Options o("map", kw);
  const int dim = dimension(o);
  const DiscretisationSpec spec = discretisation(o, dim);
  const Material mat = material(o);
  const StabilityOptions options = analysis(o);
  const MapRequest request = grid(o);
  const bool compare = o.get<bool>("exact", true, "True or False");
  o.finish();
  if (dim == 2 && request.lambda3 != 1.0)
    throw InvalidInput("lambda3 = " + num(request.lambda3) +
                       " with a 2D analysis: plane strain has lambda3 = 1 (use dimension=3)");
  StabilityMap m, ex;
  double seconds = 0.0, area = 0.0;
  {
    py::gil_scoped_release free;
    const auto t0 = Clock::now();
    const MapStates states = map_states(spec, mat, options, request.lambda3); // the CLI's
    m = compute_map(request, states.method);
    seconds = seconds_since(t0);
    if (compare) {
      ex = compute_map(request, states.exact);
      area = misclassified_area(m, ex);
    }
  }
  py::dict d = map_arrays(m);
  d["units"] = method_units();
  if (compare) {
    py::dict e = map_arrays(ex);
    d["exact_verdict"] = e["verdict"];
    d["exact_boundary"] = e["boundary"];
    d["misclassified_area_vs_exact"] = area;
  }
  d["seconds"] = seconds;
  return d;
}

py::dict exact(const py::kwargs& kw) {
  Options o("exact", kw);
  const Material mat = material(o);
  const double density = o.number("density", DiscretisationSpec{}.density);
  if (!(density > 0.0)) throw InvalidInput("density = " + num(density) + ": must be > 0");
  const MapRequest request = grid(o);
  o.finish();
  StabilityMap m;
  {
    py::gil_scoped_release free;
    m = compute_map(request, [&](const Mat<2>& F) { return exact_state<2>(mat, density, F); });
  }
  py::dict d = map_arrays(m);
  d["units"] =
      py::dict(py::arg("min_omega2") = "m^2/s^2: min over N of Q(N)/rho0 (omega^2 per kappa^2)",
               py::arg("growth_rate") = "m/s: sqrt(-min Q/rho0) (Im omega per kappa)",
               py::arg("k_critical") = "1: the critical unit direction N",
               py::arg("min_normalised") = "1: min over N of Q(N)/mu0",
               py::arg("verdict_code") = "0 stable, 1 neutral, 2 unstable, 3 degenerate");
  return d;
}

std::vector<std::string> assignments(py::object overrides, const std::string& name) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  if (py::isinstance<py::dict>(overrides)) {
    for (auto item : py::reinterpret_borrow<py::dict>(overrides)) {
      py::handle v = item.second;
      std::string value;
      if (py::isinstance<py::bool_>(v))
        value = py::cast<bool>(v) ? "true" : "false";
      else if (py::isinstance<py::str>(v))
        value = py::cast<std::string>(v);
      else
        value = py::cast<std::string>(py::repr(v));
      out.push_back(py::cast<std::string>(py::str(item.first)) + "=" + value);
    }
    return out;
  }
  if (py::isinstance<py::str>(overrides)) return {py::cast<std::string>(overrides)};
  try {
    return py::cast<std::vector<std::string>>(overrides);
  } catch (const py::cast_error&) {
    throw InvalidInput(name + " = " + py::cast<std::string>(py::repr(overrides)) +
                       ": expected a dict {'section.key': value} or a list of 'section.key=value'");
  }
}

py::dict modes(const py::kwargs& kw) {
  Options o("modes", kw);
  const std::string mesh_file = o.text("mesh", ""), scene_file = o.text("scene", "");
  const int lattice = o.get<int>("lattice", 0, "an integer");
  const std::vector<std::string> sets = assignments(o.object("set"), "set");
  const bool spacing_given = o.has("spacing");
  DiscretisationSpec spec = discretisation(o, 2);
  const Material mat = material(o);
  const double l1 = o.number("lambda1", 1.0), l2 = o.number("lambda2", 1.0);
  const std::string fix = o.text("fix", "none"), solver = o.text("solver", "auto"),
                    output = o.text("output", "");
  ModesOptions mo;
  mo.modes = o.get<int>("modes", 10, "an integer");
  o.finish();
  if (int(!mesh_file.empty()) + int(lattice != 0) + int(!scene_file.empty()) != 1)
    throw InvalidInput("give one of mesh=FILE, lattice=N, scene=FILE");
  if (solver == "auto")
    mo.solver = ModesOptions::Solver::automatic;
  else if (solver == "dense")
    mo.solver = ModesOptions::Solver::dense;
  else if (solver == "arpack")
    mo.solver = ModesOptions::Solver::arpack;
  else
    throw InvalidInput("solver = '" + solver + "': allowed are auto, dense, arpack");
  mo.validate();
  FiniteBodyRequest request;
  request.spec = spec;
  request.spacing_given = spacing_given;
  request.material = mat;
  request.mesh = mesh_file, request.scene = scene_file, request.lattice = lattice;
  request.sets = sets, request.fix = fix, request.lambda1 = l1, request.lambda2 = l2;
  const FiniteBody body = make_finite_body(request, all_scene_kinds());
  const Configuration<2>& c = body.configuration;
  ModesResult<2> r;
  {
    py::gil_scoped_release free;
    r = lowest_modes<2>(body.force(), c, body.density, body.fixed, mo);
    if (!output.empty()) write_modes(output, r, c, body.cells);
  }
  const py::ssize_t n = r.modes.size(), u = n ? r.modes[0].shape.size() : 0;
  py::array_t<std::complex<double>> omega2(n), shapes({n, u});
  py::array_t<double> ratio(n), x({py::ssize_t(c.x.size()), py::ssize_t(2)});
  py::list kinds;
  for (py::ssize_t m = 0; m < n; ++m) {
    omega2.mutable_at(m) = r.modes[m].omega2;
    ratio.mutable_at(m) = r.modes[m].omega2.real() / r.omega0_sq;
    kinds.append(r.modes[m].kind);
    for (py::ssize_t i = 0; i < u; ++i)
      shapes.mutable_at(m, i) = r.modes[m].shape(i);
  }
  for (std::size_t p = 0; p < c.x.size(); ++p)
    for (int a = 0; a < 2; ++a)
      x.mutable_at(p, a) = c.x[p](a);
  py::dict d;
  d["omega2_rad2_per_s2"] = omega2;
  d["omega2_over_omega0_sq"] = ratio;
  d["kind"] = kinds;
  d["shapes"] = shapes;
  d["positions_m"] = x;
  d["omega0_sq_rad2_s2"] = r.omega0_sq;
  d["unknowns"] = r.unknowns;
  d["expected_rigid_modes"] = r.expected_rigid;
  d["zero_modes"] = r.zero;
  d["spurious_zero_modes"] = r.spurious_zero;
  d["unstable_modes"] = r.unstable;
  d["verdict"] = to_string(r.verdict);
  d["seconds"] = py::dict(py::arg("assembly") = r.assembly_seconds,
                          py::arg("factorisation") = r.factor_seconds,
                          py::arg("eigensolver") = r.eigen_seconds);
  return d;
}

py::object run(const std::string& scene_file, py::object overrides, const py::kwargs& kw) {
  Options o("run", kw);
  RunOptions opt;
  opt.output_dir = o.text("output", "");
  opt.dry_run = o.get<bool>("dry_run", false, "True or False");
  opt.resume = !o.get<bool>("no_resume", false, "True or False");
  opt.overwrite = o.get<bool>("overwrite", false, "True or False");
  py::object log = o.object("log");
  o.finish();
  Scene scene = Scene::from_file(scene_file);
  opt.overrides = assignments(overrides, "overrides"); // recorded in summary.json
  for (const std::string& a : opt.overrides)
    scene.set(a);
  // Ctrl-C: checked between steps through the progress callback, then a checkpoint and
  // KeyboardInterrupt (as SIGINT makes mfstab run checkpoint and exit 130)
  std::atomic<bool> stop{false};
  opt.stop = &stop;
  opt.progress = [&stop](double) {
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      stop.store(true);
    }
  };
  opt.log = [log](const std::string& line) {
    if (log.is_none())
      py::module_::import("sys").attr("stderr").attr("write")("mfstab: " + line + "\n");
    else
      log(line);
  };
  // summary.json records who ran it, as the CLI's
  const std::string argv =
      py::cast<std::string>(py::str(" ").attr("join")(py::module_::import("sys").attr("argv")));
  opt.provenance = {
      {"program", "mfstab (Python module)"},
      {"version", MFSTAB_VERSION},
      {"git_revision", MFSTAB_GIT_REVISION},
      {"command_line", "mfstab.run(" + py::cast<std::string>(py::repr(py::str(scene_file))) + ", " +
                           py::cast<std::string>(py::repr(overrides)) + ") in python " + argv}};
  const RunResult r = run_scene_with_audit(std::move(scene), opt, all_scene_kinds());
  if (r.status == RunResult::Status::interrupted) {
    PyErr_SetString(PyExc_KeyboardInterrupt, r.message.c_str());
    throw py::error_already_set();
  }
  return from_json(r.summary);
}

} // namespace

PYBIND11_MODULE(mfstab, m) {
  m.doc() = "mfstab: plane-wave stability of meshfree particle discretisations (Xiao & Yang "
            "2006). Keyword options are the CLI's (--k-samples is k_samples; moduli in MPa, "
            "rotation in degrees); bad input raises ValueError with the library's message.";
  static py::exception<DegenerateDiscretisation> degenerate(m, "DegenerateDiscretisation",
                                                            PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const DegenerateDiscretisation& e) {
      degenerate(e.what());
    }
  });
  m.def("point", &point,
        "One state's verdict, growth rate, critical k and polarisation, what its quadrature "
        "points carry and the material's own verdict (mfstab point). Options: F (2 x 2 or, with "
        "dimension=3, 3 x 3 array) or lambda1, lambda2, shear, rotation (degrees), lambda3; the "
        "discretisation (kernel, integration, arrangement, weight, support, gradient, "
        "eulerian_support, stabilisation, spacing, density), the material (material, mu, "
        "lame_lambda in MPa) "
        "and the analysis (k_samples, zero_tolerance, imag_tolerance, no_refine, general_path).");
  m.def("dispersion", &dispersion, py::arg("F"), py::arg("ks") = py::none(),
        "omega^2 (rad^2/s^2, ascending real part) of D(k) (eq. 9) at state F: at the wave "
        "vectors ks (rad/m, shape (m, dim)), or with ks=None along G-X-M-Y-G (2D; "
        "points_per_leg, default 60). Method options as in point.");
  m.def("map", &map,
        "The stable-domain map (mfstab map): arrays of shape (n2, n1) over lambda1 x lambda2 "
        "(or lambda1 x gamma with axes='lambda1:gamma'), the boundary segments, and the exact "
        "material's verdicts, boundary and misclassified area (exact=False skips them). Grid "
        "options: axes, lambda1, lambda2, gamma ('lo:hi:n' or (lo, hi, n)), rotation, lambda3, "
        "dimension, boundary_tolerance, threads, no_boundary; method options as in point.");
  m.def("exact", &exact,
        "The material's own (PDE) stable domain (mfstab exact): material options, density and "
        "the grid options of map.");
  m.def("modes", &modes,
        "Lowest modes K phi = omega^2 M phi of a finite particle model (mfstab modes): one of "
        "mesh (a Gmsh file), lattice (n) or scene (a 2D scene file, with set={'key': value}); "
        "lambda1, lambda2, fix ('none' | 'boundary'), modes, solver ('auto' | 'dense' | "
        "'arpack'), output (a folder for modes.csv and mode_*.vtu), discretisation and material "
        "options.");
  m.def("run", &run, py::arg("scene"), py::arg("overrides") = py::none(),
        "Explicit dynamics of a scene file (mfstab run), returning summary.json as a dict; a "
        "periodic patch is checked against the dispersion prediction (summary['twin_check']). "
        "overrides: {'section.key': value} or ['section.key=value', ...]; options output, "
        "dry_run, no_resume, overwrite, log (a callable taking each log line; default stderr). "
        "Ctrl-C writes a checkpoint and raises KeyboardInterrupt; a rerun resumes.");
  m.attr("__version__") = MFSTAB_VERSION;
}
