#include "mfstab/atoms.hpp"

#include "mfstab/neighbour_search.hpp"

namespace mfstab {

void LennardJones::check() const {
  if (!(std::isfinite(epsilon) && epsilon > 0.0))
    throw InvalidInput("Lennard-Jones epsilon = " + num(epsilon) + ": must be a positive number");
  if (!(std::isfinite(sigma) && sigma > 0.0))
    throw InvalidInput("Lennard-Jones sigma = " + num(sigma) + ": must be a positive number");
  if (!(std::isfinite(cutoff) && cutoff > equilibrium_distance()))
    throw InvalidInput("Lennard-Jones cutoff = " + num(cutoff) +
                       ": must exceed the nearest-neighbour distance 2^(1/6) sigma = " +
                       num(equilibrium_distance()));
}

template <int dim>
std::vector<Bond<dim>> find_bonds(const std::vector<Vec<dim>>& x, const PeriodicBox<dim>& box,
                                  double cutoff) {
  if (!(std::isfinite(cutoff) && cutoff > 0.0))
    throw InvalidInput("bond cutoff = " + num(cutoff) + ": must be a positive number");
  std::vector<Bond<dim>> bonds;
  if (x.empty()) return bonds;
  const NeighbourSearch<dim> search(x, box, cutoff);
  for (int i = 0; i < static_cast<int>(x.size()); ++i)
    search.for_each_within(x[i],
                           [&](int j, const Vec<dim>&, const Eigen::Matrix<int, dim, 1>& image) {
                             // the minimal image is unique (cutoff <= half the box), so each pair is seen once from i
                             if (j > i) bonds.push_back(Bond<dim>{i, j, image});
                           });
  return bonds;
}

template <int dim>
double pair_energy(const LennardJones& potential, const std::vector<Bond<dim>>& bonds,
                   const std::vector<Vec<dim>>& x, const Mat<dim>& cell, PairOutputs<dim>* out) {
  const std::size_t n = x.size();
  if (out) {
    out->force.assign(n, Vec<dim>::Zero());
    out->atom_energy.assign(n, 0.0);
    out->atom_virial.assign(n, Mat<dim>::Zero());
  }
  double energy = 0.0;
  for (const Bond<dim>& b : bonds) {
    const Vec<dim> d = x[b.j] + cell * b.image.template cast<double>() - x[b.i];
    const double r = d.norm();
    if (r >= potential.cutoff) continue;
    if (!(r > 0.0))
      throw InvalidInput("atoms " + std::to_string(b.i) + " and " + std::to_string(b.j) +
                         " coincide: a bond needs a positive length");
    const double phi = potential.energy(r);
    energy += phi;
    if (!out) continue;
    const double dphi = potential.derivative(r);
    const Vec<dim> f = (dphi / r) * d; // force on i; -f on j
    out->force[b.i] += f;
    out->force[b.j] -= f;
    out->atom_energy[b.i] += 0.5 * phi;
    out->atom_energy[b.j] += 0.5 * phi;
    const Mat<dim> w = (0.5 * dphi / r) * (d * d.transpose());
    out->atom_virial[b.i] += w;
    out->atom_virial[b.j] += w;
  }
  return energy;
}

template std::vector<Bond<1>> find_bonds<1>(const std::vector<Vec<1>>&, const PeriodicBox<1>&,
                                            double);
template std::vector<Bond<2>> find_bonds<2>(const std::vector<Vec<2>>&, const PeriodicBox<2>&,
                                            double);
template std::vector<Bond<3>> find_bonds<3>(const std::vector<Vec<3>>&, const PeriodicBox<3>&,
                                            double);
template double pair_energy<1>(const LennardJones&, const std::vector<Bond<1>>&,
                               const std::vector<Vec<1>>&, const Mat<1>&, PairOutputs<1>*);
template double pair_energy<2>(const LennardJones&, const std::vector<Bond<2>>&,
                               const std::vector<Vec<2>>&, const Mat<2>&, PairOutputs<2>*);
template double pair_energy<3>(const LennardJones&, const std::vector<Bond<3>>&,
                               const std::vector<Vec<3>>&, const Mat<3>&, PairOutputs<3>*);

} // namespace mfstab
