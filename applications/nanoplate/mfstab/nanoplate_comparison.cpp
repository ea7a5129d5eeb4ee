#include "mfstab/nanoplate_comparison.hpp"

#include "mfstab/neighbour_search.hpp"
#include "mfstab/timing.hpp"

#include <algorithm>

namespace mfstab {

void NanoplateComparisonOptions::validate() const {
  if (particles.empty()) throw InvalidInput("particle counts: at least one is needed");
  for (int n : particles)
    if (n < 4 || n > 2000)
      throw InvalidInput("particles per side = " + std::to_string(n) + ": allowed 4 to 2000");
  if (!(stress_radius > 0.5 && stress_radius <= 50.0))
    throw InvalidInput("stress averaging radius = " + num(stress_radius) +
                       " lattice spacings: allowed (0.5, 50]");
  if (!(force_tolerance > 0.0))
    throw InvalidInput("LAMMPS force tolerance = " + num(force_tolerance) + ": must be > 0");
  if (!lammps_available(lmp))
    throw InvalidInput("LAMMPS executable '" + lmp + "': not found (apt-get install lammps)");
}

namespace {

bool crosses_crack(const Vec<2>& p, const Vec<2>& q, const Vec<2>& a, const Vec<2>& b) {
  auto cross = [](const Vec<2>& u, const Vec<2>& v) { return u(0) * v(1) - u(1) * v(0); };
  const Vec<2> d = q - p, e = b - a, w = a - p;
  const double den = cross(d, e);
  if (den == 0.0) return false;
  const double t = cross(w, e) / den, u = cross(w, d) / den;
  return t > 0.0 && t < 1.0 && u >= 0.0 && u <= 1.0;
}

} // namespace

std::vector<Mat<2>> averaged_virial_stress(const AtomicPlate& plate, const std::vector<Vec<2>>& x,
                                           const std::vector<Mat<2>>& W, double radius) {
  const std::vector<Vec<2>>& X = plate.x;
  PeriodicBox<2> box;
  box.periodic = {false, false};
  Vec<2> hi = X.front();
  for (const Vec<2>& p : X)
    hi = hi.cwiseMax(p);
  box.cell = (hi + Vec<2>::Constant(2.0 * radius)).asDiagonal();
  const NeighbourSearch<2> search(X, box, radius);
  const double V0 = 0.5 * std::sqrt(3.0) * plate.spacing * plate.spacing;
  const double W_plate = plate.width(), L = plate.crack_length, yc = plate.crack_y();
  const Vec<2> ca(0.5 * (W_plate - L), yc), cb(0.5 * (W_plate + L), yc);
  std::vector<Mat<2>> out(X.size(), Mat<2>::Zero());
  for (std::size_t i = 0; i < X.size(); ++i) {
    Mat<2> sumW = Mat<2>::Zero(), dD = Mat<2>::Zero(), DD = Mat<2>::Zero();
    int n = 0;
    search.for_each_within(X[i], [&](int j, const Vec<2>& D, const Eigen::Matrix<int, 2, 1>&) {
      if (L > 0.0 && crosses_crack(X[i], X[j], ca, cb)) return; // not seen past the crack
      sumW += W[j];
      ++n;
      const Vec<2> d = x[j] - x[i];
      dD += d * D.transpose(), DD += D * D.transpose();
    });
    const double J = DD.determinant() > 0.0 ? (dD * DD.inverse()).determinant() : 1.0;
    out[i] = sumW / (n * V0 * J);
  }
  return out;
}

NanoplateComparison compare_nanoplate(const NanoplateSettings& p,
                                      const NanoplateComparisonOptions& options) {
  p.validate();
  options.validate();
  NanoplateComparison out;
  out.plate = p.atomic_plate();
  std::vector<NanoplateSettings> rule_settings;
  for (CrackRule r : options.rules.empty() ? std::vector<CrackRule>{p.crack_rule} : options.rules) {
    rule_settings.push_back(p);
    rule_settings.back().crack_rule = r;
  }
  // every meshfree model is built first, so that a bad particle count fails before LAMMPS runs
  for (const NanoplateSettings& q : rule_settings)
    for (int n : options.particles)
      (void)build_nanoplate(q, n);
  LammpsLoading load;
  load.top_displacement = load_path(p);
  load.force_tolerance = options.force_tolerance;
  out.mm = run_lammps_plate(options.lmp, options.work_dir, out.plate, p.material.potential, load);
  out.mm_seconds = out.mm.seconds;
  for (const LammpsFrame& f : out.mm.frames)
    out.mm_strain_energy.push_back(f.energy - out.mm.frames[0].energy);
  const double cutoff = p.material.potential.cutoff;
  const std::vector<Bond<2>> bonds = plate_bonds(out.plate, out.mm.frames[0].x, cutoff);
  for (const LammpsFrame& f : out.mm.frames) {
    int broken = 0;
    for (const Bond<2>& b : bonds)
      broken += (f.x[b.j] - f.x[b.i]).norm() >= cutoff ? 1 : 0;
    out.mm_broken_bonds.push_back(broken);
  }
  while (out.last_intact + 1 < out.mm.frames.size() &&
         out.mm_broken_bonds[out.last_intact + 1] == 0)
    ++out.last_intact;
  out.stress_steps = {out.last_intact};
  if (out.last_intact + 1 != out.mm.frames.size())
    out.stress_steps.push_back(out.mm.frames.size() - 1);
  for (std::size_t s : out.stress_steps)
    out.mm_stress.push_back(averaged_virial_stress(out.plate, out.mm.frames[s].x,
                                                   out.mm.frames[s].atom_virial,
                                                   options.stress_radius * p.material.spacing));
  std::vector<Vec<2>> u_mm(out.plate.x.size());
  for (std::size_t r = 0; r < rule_settings.size(); ++r)
    for (std::size_t k = 0; k < options.particles.size(); ++k) {
      const NanoplateSettings& q = rule_settings[r];
      MeshfreeComparison mc;
      mc.rule = q.crack_rule;
      const auto t0 = Clock::now();
      // the model is built again inside the timing: the meshfree cost is construction + solves
      const NanoplateModel m = build_nanoplate(q, options.particles[k]);
      mc.run = run_nanoplate(m, q, load.top_displacement);
      mc.run.seconds = seconds_since(t0);
      out.meshfree_seconds_total += mc.run.seconds;
      const auto t1 = Clock::now();
      const ParticleProbe probe(*m.force, out.plate.x);
      std::vector<Vec<2>> u_pm;
      for (std::size_t s = 0; s < mc.run.steps.size(); ++s) {
        Configuration<2> c;
        c.x = mc.run.steps[s].x;
        const bool stresses = std::find(out.stress_steps.begin(), out.stress_steps.end(), s) !=
                                  out.stress_steps.end() &&
                              options.particles[k] == options.stress_particles && r == 0;
        std::vector<Mat<2>> sigma;
        probe.evaluate(c, u_pm, stresses ? &sigma : nullptr);
        if (stresses) mc.stress_at_atoms.push_back(std::move(sigma));
        for (std::size_t a = 0; a < u_mm.size(); ++a)
          u_mm[a] = out.mm.frames[s].x[a] - out.mm.frames[0].x[a];
        mc.l2_error.push_back(s == 0 ? 0.0 : relative_l2_error(u_mm, u_pm));
      }
      mc.probe_seconds = seconds_since(t1);
      out.meshfree.push_back(std::move(mc));
    }
  return out;
}

} // namespace mfstab
