// Fixed-radius neighbour search by cell lists, with periodic images.
//
// Points are binned in the fractional coordinates s = B^-1 x of the box B (the current cell for a
// periodic model; the points' bounding box otherwise) into cells no narrower than the cutoff, so a
// query visits 3^dim cells: O(1) work per query for a uniform point density, O(N) to build.
// Along periodic directions the offset to a point is its minimal image; that image is unique
// because the cutoff must not exceed half the cell's width there (checked, InvalidInput otherwise).
//
// Example:
//   NeighbourSearch<2> search(points, box, 2.0 * h);
//   search.for_each_within(x, [&](int j, const Vec<2>& d, const Eigen::Vector2i& image) { ... });
//   // d = points[j] + box.cell * image - x, |d| < cutoff
#pragma once

#include "mfstab/particle_model.hpp"

#include <cmath>
#include <vector>

namespace mfstab {

template <int dim>
class NeighbourSearch {
public:
  using Image = Eigen::Matrix<int, dim, 1>;

  NeighbourSearch(const std::vector<Vec<dim>>& points, const PeriodicBox<dim>& box, double cutoff);

  double cutoff() const { return cutoff_; }

  /// Calls fn(j, d, image) for every point j with |d| < cutoff, d = points[j] + cell * image - x.
  template <class Fn>
  void for_each_within(const Vec<dim>& x, Fn&& fn) const;

private:
  const std::vector<Vec<dim>>* points_;
  PeriodicBox<dim> box_;
  Mat<dim> inverse_cell_;
  Vec<dim> origin_; // fractional coordinate of cell 0's lower corner
  Vec<dim> extent_; // fractional extent covered by the cells
  std::array<int, dim> ncell_{};
  double cutoff_;
  std::vector<int>
      cell_start_; // CSR: points of cell c are sorted_[cell_start_[c] .. cell_start_[c+1])
  std::vector<int> sorted_;

  std::array<int, dim> cell_of(const Vec<dim>& s) const;
};

template <int dim>
template <class Fn>
void NeighbourSearch<dim>::for_each_within(const Vec<dim>& x, Fn&& fn) const {
  const Vec<dim> s = inverse_cell_ * x;
  const std::array<int, dim> c0 = cell_of(s);
  const double cut2 = cutoff_ * cutoff_;
  std::array<int, dim> lo{}, hi{};
  for (int a = 0; a < dim; ++a) {
    if (box_.periodic[a] && ncell_[a] < 3) {
      lo[a] = 0;
      hi[a] = ncell_[a] - 1;
    } else {
      lo[a] = c0[a] - 1;
      hi[a] = c0[a] + 1;
      if (!box_.periodic[a]) {
        lo[a] = std::max(lo[a], 0);
        hi[a] = std::min(hi[a], ncell_[a] - 1);
      }
    }
  }
  std::array<int, dim> c = lo;
  while (true) {
    int flat = 0;
    for (int a = dim - 1; a >= 0; --a) {
      const int ca = box_.periodic[a] ? ((c[a] % ncell_[a]) + ncell_[a]) % ncell_[a] : c[a];
      flat = flat * ncell_[a] + ca;
    }
    for (int k = cell_start_[flat]; k < cell_start_[flat + 1]; ++k) {
      const int j = sorted_[k];
      Vec<dim> d = (*points_)[j] - x;
      Image image = Image::Zero();
      if (box_.any_periodic()) {
        const Vec<dim> ds = inverse_cell_ * d;
        for (int a = 0; a < dim; ++a)
          if (box_.periodic[a]) image(a) = -static_cast<int>(std::lround(ds(a)));
        d += box_.cell * image.template cast<double>();
      }
      if (d.squaredNorm() < cut2)
        fn(j, static_cast<const Vec<dim>&>(d), static_cast<const Image&>(image));
    }
    int a = 0;
    for (; a < dim; ++a) {
      if (++c[a] <= hi[a]) break;
      c[a] = lo[a];
    }
    if (a == dim) break;
  }
}

extern template class NeighbourSearch<1>;
extern template class NeighbourSearch<2>;
extern template class NeighbourSearch<3>;

} // namespace mfstab
