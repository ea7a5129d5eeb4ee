// Symmetry planes by mirror particles: the usual meshfree symmetry condition for a model that is
// one half, quarter or eighth of a symmetric body (e.g. the quarter Taylor bar).
//
// The planes are normal to coordinate axes, X_a = p_a for each flagged axis a. A particle J at
// X_J has a mirror image for every non-empty set m of flagged axes (a bit mask),
//   X_J^m = R_m X_J,   x_J^m = R_m x_J,   (R_m y)_a = 2 p_a - y_a for a in m, y_a otherwise,
// so its displacement is reflected, u_J^m = S_m u_J with S_m = diag(+-1). The images are not
// unknowns: kernels near a plane see them as neighbours (the support is two-sided, as in the
// whole body), and a force f acting on an image acts on its particle as S_m f. A particle on
// plane a is its own image across a, so the images of mask m are kept only for particles off
// every plane in m. Quadrature points and masses belong to the modelled part alone, a particle
// on k planes carrying 1 / 2^k of its volume in the whole body: then the quarter's energy is a
// quarter of the whole body's for every symmetric motion, and m_I a_I is the whole body's force
// on particle I in each direction along its planes. The normal velocity on a plane is held by
// the scene (symmetry: zero).
#pragma once

#include "mfstab/types.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace mfstab {

template <int dim>
struct MirrorPlanes {
  std::array<bool, dim> mirrored{}; // axis a has the plane X_a = position(a)
  Vec<dim> position = Vec<dim>::Zero();

  bool any() const {
    for (bool m : mirrored)
      if (m) return true;
    return false;
  }
  /// Every non-empty mask of flagged axes (bit a = reflected across the plane normal to axis a).
  std::vector<unsigned> masks() const {
    unsigned flagged = 0;
    for (int a = 0; a < dim; ++a)
      if (mirrored[a]) flagged |= 1u << a;
    std::vector<unsigned> out;
    for (unsigned m = 1; m < (1u << dim); ++m)
      if ((m & ~flagged) == 0) out.push_back(m);
    return out;
  }
  /// R_m y: a point (reference or current) reflected across the planes of mask m.
  template <class S>
  Vec<dim, S> reflect_point(const Vec<dim, S>& y, unsigned mask) const {
    Vec<dim, S> r = y;
    for (int a = 0; a < dim; ++a)
      if (mask >> a & 1u) r(a) = S(2.0 * position(a)) - y(a);
    return r;
  }
  /// S_m v: a displacement, offset or force reflected (its components along m change sign).
  template <class S>
  static Vec<dim, S> reflect_vector(const Vec<dim, S>& v, unsigned mask) {
    Vec<dim, S> r = v;
    for (int a = 0; a < dim; ++a)
      if (mask >> a & 1u) r(a) = -v(a);
    return r;
  }
  /// +1 or -1: the sign S_m gives component a.
  static double sign(unsigned mask, int a) { return (mask >> a & 1u) ? -1.0 : 1.0; }
  /// Whether X lies on the plane of axis a (within tol, m).
  bool on_plane(const Vec<dim>& X, int a, double tol) const {
    return mirrored[a] && std::abs(X(a) - position(a)) <= tol;
  }
  /// Whether the image of mask m of a particle at X is a distinct point (X on none of m's planes).
  bool distinct_image(const Vec<dim>& X, unsigned mask, double tol) const {
    for (int a = 0; a < dim; ++a)
      if ((mask >> a & 1u) && on_plane(X, a, tol)) return false;
    return true;
  }
  /// Calls fn(j, d, image, mask) for every neighbour of the point y that the neighbour search
  /// (neighbour_search.hpp) finds within its cutoff: first the particles themselves (mask 0,
  /// d = y_j + cell image - y), then their distinct mirror images (d = R_m y_j - y = S_m (y_j -
  /// R_m y)). X holds the reference positions that tell which particles lie on a plane (tol, m).
  template <class Search, class Fn>
  void for_each_neighbour(const Search& search, const Vec<dim>& y, const std::vector<Vec<dim>>& X,
                          double tol, const Fn& fn) const {
    search.for_each_within(
        y, [&](int j, const Vec<dim>& d, const Eigen::Matrix<int, dim, 1>& n) { fn(j, d, n, 0u); });
    // the images of mask m can lie within the cutoff only if y is within it of each of m's
    // planes (no allocation: this runs per point and step on the Eulerian path)
    unsigned near = 0;
    for (int a = 0; a < dim; ++a)
      if (mirrored[a] && std::abs(y(a) - position(a)) < search.cutoff()) near |= 1u << a;
    for (unsigned m = 1; m < (1u << dim); ++m) {
      if ((m & ~near) != 0) continue;
      search.for_each_within(reflect_point(y, m),
                             [&](int j, const Vec<dim>& d, const Eigen::Matrix<int, dim, 1>& n) {
                               if (distinct_image(X[j], m, tol)) fn(j, reflect_vector(d, m), n, m);
                             });
    }
  }
  /// 2^k for a point on k planes: how many copies of it the whole body holds per modelled one.
  int multiplicity(const Vec<dim>& X, double tol) const {
    int k = 1;
    for (int a = 0; a < dim; ++a)
      if (on_plane(X, a, tol)) k *= 2;
    return k;
  }
};

} // namespace mfstab
