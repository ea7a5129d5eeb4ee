// NumPy arrays to and from the library's types, for the Python module's calls.
#pragma once

#include "mfstab/types.hpp"

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>

namespace mfstab::python {

namespace py = pybind11;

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

/// A dim x dim matrix of finite numbers from an array-like; throws InvalidInput naming `name`.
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

/// A JSON value as the Python object json.loads makes of it.
inline py::object from_json(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

} // namespace mfstab::python
