// modes(): the lowest modes of a finite particle model (mfstab modes).
#include "calls.hpp"

#include "mfstab/all_scene_kinds.hpp"
#include "mfstab/finite_body.hpp"
#include "mfstab/finite_body_problem.hpp"
#include "mfstab/mode_output.hpp"
#include "mfstab/modes_options.hpp"

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace mfstab::python {

namespace {

inline constexpr OptionName output_keyword{
    "output", "", "", "a folder for modes.csv and mode_*.vtu (none: nothing written)"};

} // namespace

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

void modes_keywords(const OptionSource& s) {
  read_modes_request(s);
  s.text(output_keyword, "");
}

py::dict modes(const py::kwargs& kw) {
  KeywordOptions o("modes", kw);
  const std::vector<std::string> sets = assignments(o.object("set"), "set");
  ModesRequest request = read_modes_request(o);
  const std::string output = o.text(output_keyword, "");
  o.finish();
  require_one_body(o, request.body);
  request.body.sets = sets;
  const ModesOptions& mo = request.modes;
  const FiniteBody body = make_finite_body(request.body, all_scene_kinds());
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

} // namespace mfstab::python
