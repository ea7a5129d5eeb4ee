#include "mfstab/atomic_plate.hpp"

#include <cmath>

namespace mfstab {

double AtomicPlate::crack_y() const {
  const int jc = (ny - 1) / 2;
  return (jc + 0.5) * 0.5 * std::sqrt(3.0) * spacing;
}

AtomicPlate make_atomic_plate(int nx, int ny, double spacing, double crack_length) {
  if (nx < 4 || ny < 4)
    throw InvalidInput("plate of " + std::to_string(nx) + " x " + std::to_string(ny) +
                       " atoms: allowed at least 4 x 4");
  if (!(std::isfinite(spacing) && spacing > 0.0))
    throw InvalidInput("lattice spacing a = " + num(spacing) + ": must be a positive number");
  AtomicPlate p;
  p.nx = nx, p.ny = ny, p.spacing = spacing, p.crack_length = crack_length;
  if (!(std::isfinite(crack_length) && crack_length >= 0.0 && crack_length < p.width()))
    throw InvalidInput("crack length = " + num(crack_length) +
                       ": must lie inside the plate, 0 <= L < width " + num(p.width()));
  const double h = 0.5 * std::sqrt(3.0) * spacing;
  const int jc = (ny - 1) / 2;
  const double xc = 0.5 * p.width();
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec<2> x((i + (j % 2 ? 0.5 : 0.0)) * spacing, j * h);
      p.x.push_back(x);
      AtomGroup g = AtomGroup::interior;
      if (j == 0) g = AtomGroup::bottom;
      if (j == ny - 1) g = AtomGroup::top;
      if (crack_length > 0.0 && std::abs(x(0) - xc) <= 0.5 * crack_length) {
        if (j == jc) g = AtomGroup::lower_face;
        if (j == jc + 1) g = AtomGroup::upper_face;
      }
      p.group.push_back(g);
    }
  return p;
}

std::vector<Bond<2>> plate_bonds(const AtomicPlate& plate, const std::vector<Vec<2>>& y,
                                 double cutoff) {
  PeriodicBox<2> box;
  box.periodic = {false, false};
  Vec<2> lo = y.front(), hi = y.front();
  for (const Vec<2>& p : y)
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  box.cell = (hi - lo + Vec<2>::Constant(2.0 * cutoff)).asDiagonal();
  std::vector<Bond<2>> all = find_bonds(y, box, cutoff), kept;
  kept.reserve(all.size());
  for (const Bond<2>& b : all) {
    const AtomGroup gi = plate.group[b.i], gj = plate.group[b.j];
    const bool across = (gi == AtomGroup::lower_face && gj == AtomGroup::upper_face) ||
                        (gi == AtomGroup::upper_face && gj == AtomGroup::lower_face);
    if (!across) kept.push_back(b);
  }
  return kept;
}

} // namespace mfstab
