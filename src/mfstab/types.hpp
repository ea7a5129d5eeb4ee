// Small fixed-size tensors and the library's error types.
//
// Units: mfstab works in SI internally (lengths in m, stresses in Pa, density in kg/m^3, time in
// s). Command-line programs may accept other units (moduli in MPa) and convert once at the
// boundary.
#pragma once

#include <Eigen/Dense>
#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace mfstab {

/// Column vector of `dim` components, scalar type `S` (double, or an automatic-differentiation
/// type).
template <int dim, class S = double>
using Vec = Eigen::Matrix<S, dim, 1>;

/// dim x dim matrix (deformation gradients, stresses, moment matrices).
template <int dim, class S = double>
using Mat = Eigen::Matrix<S, dim, dim>;

using Vec3 = Vec<3>;
using Mat3 = Mat<3>;

/// Fourth-order tensor A_iJkL stored as a (dim*dim) x (dim*dim) matrix: row i*dim+J, column
/// k*dim+L.
template <int dim>
using Tensor4 = Eigen::Matrix<double, dim * dim, dim * dim>;

/// Bad input: a value outside its allowed range. The message names the value and what is allowed.
class InvalidInput : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

/// The discretisation itself breaks down at some point (e.g. the corrected-gradient moment matrix
/// is singular because the kernel lost its neighbours, or a mesh element is inverted). The message
/// names the point and the offending value.
class DegenerateDiscretisation : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Formats a number for messages with 6 significant digits ("1e-08", "0.25").
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Formats a number for data files and reports with 12 significant digits (as "%.12g" does;
/// to_chars is several times faster than snprintf for tables of many numbers).
inline std::string fmt(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 12);
  return std::string(buf, r.ptr);
}

/// Formats a vector as "(a, b, c)" for error messages.
template <class Derived>
std::string format_point(const Eigen::MatrixBase<Derived>& v) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) s += ", ";
    s += num(static_cast<double>(v(i)));
  }
  return s + ")";
}

/// Strips automatic-differentiation derivatives: the plain value of a scalar.
inline double value_of(double x) {
  return x;
}
template <class S>
double value_of(const S& x) {
  return x.value();
}

} // namespace mfstab
