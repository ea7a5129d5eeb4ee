// map() and exact(): the stable-domain maps of a discretisation and of the material, as arrays.
#include "arrays.hpp"
#include "calls.hpp"

#include "mfstab/analysis_options.hpp"
#include "mfstab/map_job.hpp"
#include "mfstab/method_options.hpp"
#include "mfstab/stability_map.hpp"
#include "mfstab/timing.hpp"

#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include <memory>

namespace mfstab::python {

namespace {

inline constexpr OptionName exact_keyword{
    "exact", "", "", "also compute the exact material's verdicts, boundary and misclassified area"};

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

struct MapArgs {
  int dim = 2;
  DiscretisationSpec spec;
  Material material;
  StabilityOptions options;
  MapRequest request;
  bool compare = true; // with the exact material's map
};

MapArgs read_map_args(const OptionSource& s) {
  MapArgs a;
  a.dim = read_dimension(s);
  a.spec = read_discretisation(s, a.dim);
  a.material = read_material(s);
  a.options = read_stability_options(s);
  a.request = read_map_grid(s);
  a.request.locate_boundary = read_locate_boundary(s);
  a.compare = s.flag(exact_keyword, true);
  return a;
}

struct ExactArgs {
  Material material;
  double density = 0.0;
  MapRequest request;
};

ExactArgs read_exact_args(const OptionSource& s) {
  ExactArgs a;
  a.material = read_material(s);
  a.density = read_density(s);
  a.request = read_map_grid(s);
  a.request.locate_boundary = read_locate_boundary(s);
  return a;
}

} // namespace

void map_keywords(const OptionSource& s) {
  read_map_args(s);
}

void exact_keywords(const OptionSource& s) {
  read_exact_args(s);
}

py::dict map(const py::kwargs& kw) {
  KeywordOptions o("map", kw);
  const MapArgs a = read_map_args(o);
  o.finish();
  const DiscretisationSpec& spec = a.spec;
  const Material& mat = a.material;
  const StabilityOptions& options = a.options;
  const MapRequest& request = a.request;
  const bool compare = a.compare;
  if (a.dim == 2 && request.lambda3 != 1.0)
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
  KeywordOptions o("exact", kw);
  const ExactArgs a = read_exact_args(o);
  o.finish();
  StabilityMap m;
  {
    py::gil_scoped_release free;
    m = compute_map(a.request,
                    [&](const Mat<2>& F) { return exact_state<2>(a.material, a.density, F); });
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

} // namespace mfstab::python
