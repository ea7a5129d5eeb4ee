#include "mfstab/neighbour_search.hpp"

#include <algorithm>
#include <limits>

namespace mfstab {

template <int dim>
NeighbourSearch<dim>::NeighbourSearch(const std::vector<Vec<dim>>& points,
                                      const PeriodicBox<dim>& box, double cutoff)
    : points_(&points), box_(box), cutoff_(cutoff) {
  if (!(cutoff > 0.0) || !std::isfinite(cutoff))
    throw InvalidInput("neighbour search cutoff = " + num(cutoff) +
                       " m: must be positive and finite");
  if (!(std::abs(box.cell.determinant()) > 0.0))
    throw InvalidInput("periodic cell is singular (det = " + num(box.cell.determinant()) +
                       "): cell vectors must be independent");
  inverse_cell_ = box.cell.inverse();
  // Fractional range covered: [0, 1) along periodic directions, the points' bounding box otherwise.
  Vec<dim> smin = Vec<dim>::Constant(std::numeric_limits<double>::max());
  Vec<dim> smax = Vec<dim>::Constant(std::numeric_limits<double>::lowest());
  for (const Vec<dim>& p : points) {
    const Vec<dim> s = inverse_cell_ * p;
    smin = smin.cwiseMin(s);
    smax = smax.cwiseMax(s);
  }
  for (int a = 0; a < dim; ++a) {
    const double width = 1.0 / inverse_cell_.row(a).norm(); // perpendicular width of the cell
    if (box.periodic[a]) {
      if (cutoff > 0.5 * width)
        throw InvalidInput("periodic cell too small for the cutoff: width " + num(width) +
                           " m along direction " + std::to_string(a) + " but cutoff " +
                           num(cutoff) + " m; the width must be at least twice the cutoff");
      origin_(a) = 0.0;
      extent_(a) = 1.0;
    } else {
      if (points.empty()) smin(a) = smax(a) = 0.0;
      origin_(a) = smin(a);
      extent_(a) = std::max(smax(a) - smin(a), 1e-300);
    }
    const double span = extent_(a) * width;
    ncell_[a] = std::max(1, static_cast<int>(std::floor(span / cutoff)));
    ncell_[a] = std::min(ncell_[a], 1 << 20);
  }
  int total = 1;
  for (int a = 0; a < dim; ++a)
    total *= ncell_[a];
  cell_start_.assign(total + 1, 0);
  std::vector<int> cell(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::array<int, dim> c = cell_of(inverse_cell_ * points[i]);
    int flat = 0;
    for (int a = dim - 1; a >= 0; --a)
      flat = flat * ncell_[a] + c[a];
    cell[i] = flat;
    ++cell_start_[flat + 1];
  }
  for (int c = 0; c < total; ++c)
    cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(points.size());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i)
    sorted_[fill[cell[i]]++] = static_cast<int>(i);
}

template <int dim>
std::array<int, dim> NeighbourSearch<dim>::cell_of(const Vec<dim>& s) const {
  std::array<int, dim> c{};
  for (int a = 0; a < dim; ++a) {
    double t = (s(a) - origin_(a)) / extent_(a);
    if (box_.periodic[a]) t -= std::floor(t);
    const int k = static_cast<int>(std::floor(t * ncell_[a]));
    c[a] = std::clamp(k, 0, ncell_[a] - 1);
  }
  return c;
}

template class NeighbourSearch<1>;
template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

} // namespace mfstab
