#include "mfstab/chain_scene.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/scene_settings.hpp"
#include "mfstab/timing.hpp"

#include <cmath>
#include <sstream>

namespace mfstab {

void ChainRunSettings::validate() const {
  if (!(std::isfinite(dt) && dt > 0.0 && dt <= 0.1))
    throw InvalidInput(
        "run.dt = " + num(dt) +
        " tau: allowed (0, 0.1] (the chain's leapfrog limit is 2/omega_max = 0.132)");
  if (!(end_time >= 0.0 && measure_time >= 0.0))
    throw InvalidInput("run.end_time = " + num(end_time) + ", measure.time = " + num(measure_time) +
                       ": must not be negative");
  if (sample_every < 1) throw InvalidInput("run.sample_every must be >= 1");
}

ChainSettings read_chain_settings(const Scene& s) {
  ChainSettings c;
  c.kind = scene_choice(s, "chain.model", ChainModelKind::bridging);
  c.full_atoms = int(s.integer("chain.full_atoms", 2001, 3, 10000000));
  c.atoms = int(s.integer("chain.atoms", 1001, 3, 10000000));
  c.particles = int(s.integer("chain.particles", 100, 2, 1000000));
  c.spacing = s.number("chain.spacing", 10.0);
  c.potential.epsilon = s.number("potential.epsilon", 1.0);
  c.potential.sigma = s.number("potential.sigma", 1.0);
  c.potential.cutoff =
      s.number("potential.cutoff", 1.5) * c.potential.equilibrium_distance(); // in r0
  c.atom_mass = s.number("potential.mass", 1.0);
  const std::string material = s.text("continuum.material", "cauchy-born-lj-chain");
  if (material == "cauchy-born-lj-chain")
    c.material = chain_cauchy_born_material(c.potential);
  else if (material == "small-strain")
    c.material = chain_small_strain_material(c.potential);
  else
    throw InvalidInput("continuum.material = '" + material +
                       "': allowed cauchy-born-lj-chain, small-strain");
  c.integration = scene_choice(s, "continuum.integration", Integration::stress_points);
  c.kernel.support_ratio = s.number("continuum.support", 2.0);
  c.kernel.weight = scene_choice(s, "continuum.weight", WeightKind::quartic);
  c.overlap = s.number("bridging.overlap", 10.0);
  c.md_weight = {s.number("bridging.md_weight_left", 1.0),
                 s.number("bridging.md_weight_right", 0.0)};
  c.continuum_weight = {s.number("bridging.continuum_weight_left", 0.0),
                        s.number("bridging.continuum_weight_right", 1.0)};
  c.weight_floor = s.number("bridging.weight_floor", 1e-3);
  c.coupling.matrix = scene_choice(s, "bridging.multipliers", MultiplierMatrix::lumped);
  c.coupling.displacement_correction = s.boolean("bridging.displacement_correction", false);
  c.functions = scene_choice(s, "bridging.functions", ConstraintFunctions::linear);
  c.band = int(s.integer("handshake.band", 1, 1, 10000000));
  c.graded = s.boolean("handshake.graded", true);
  c.grading = s.number("handshake.grading", 1.25);
  c.wave.amplitude = s.number("wave.amplitude", 0.015);
  c.wave.width = s.number("wave.width", 50.0);
  c.wave.cut = s.number("wave.cut", 150.0);
  c.wave.modulation = s.number("wave.modulation", 0.05);
  c.wave.wavelength = s.number("wave.wavelength", 6.25);
  c.wave.centre = s.number("wave.centre", 600.0);
  c.wave.wavenumber = s.number("wave.wavenumber", 0.0);
  const std::string motion = s.text("wave.motion", "right");
  if (motion != "right" && motion != "rest")
    throw InvalidInput("wave.motion = '" + motion + "': allowed right, rest");
  c.wave.right_going = motion == "right";
  c.validate();
  return c;
}

ChainRunSettings read_chain_run(const Scene& s) {
  ChainRunSettings r;
  r.dt = s.number("run.dt", 0.02);
  r.end_time = s.number("run.end_time", 0.0);
  r.sample_every = s.integer("run.sample_every", 50, 1, 100000000);
  r.measure_time = s.number("measure.time", 0.0);
  std::stringstream list(s.text("measure.snapshots", ""));
  std::string item;
  while (std::getline(list, item, ',')) {
    if (item.find_first_not_of(' ') == std::string::npos) continue;
    try {
      r.snapshots.push_back(std::stod(item));
    } catch (const std::exception&) {
      throw InvalidInput("measure.snapshots: '" + item + "' is not a time (a comma list in tau)");
    }
  }
  r.validate();
  return r;
}

double default_measure_time(const ChainModel& model) {
  const ChainWave& w = model.settings().wave;
  const double r0 = model.r0(), c = model.wave_speed();
  const double k = w.wavenumber > 0.0   ? w.wavenumber
                   : w.modulation > 0.0 ? 2.0 * 3.14159265358979323846 / w.wavelength
                                        : 0.0;
  const double cg = c * std::cos(0.5 * k);
  const double tail = (w.centre - w.cut) * r0;
  return 1.1 * (model.molecular_end() - tail) / cg;
}

ChainRunRecord run_chain(ChainModel& model, const ChainRunSettings& rs, ChainModel* reference) {
  rs.validate();
  ChainRunRecord rec;
  rec.measure_time = rs.measure_time > 0.0 ? rs.measure_time : default_measure_time(model);
  const double end = rs.end_time > 0.0 ? rs.end_time : 1.25 * rec.measure_time;
  if (rec.measure_time > end)
    throw InvalidInput("measure.time = " + num(rec.measure_time) +
                       " tau: after run.end_time = " + num(end) + " tau");
  const Leapfrog lf(rs.dt);
  LeapfrogState s = model.initial_state(), sr;
  lf.start(model.system(), s);
  std::vector<std::array<double, 2>> da, dr;
  const double X_B = model.overlap_start();
  if (reference) {
    sr = reference->initial_state();
    lf.start(reference->system(), sr);
  }
  rec.E0 = model.energies(s.x, s.v).total();
  const long steps = std::lround(end / rs.dt);
  const long measure_step = std::lround(rec.measure_time / rs.dt);
  std::vector<long> snap_steps;
  for (double t : rs.snapshots)
    snap_steps.push_back(std::lround(t / rs.dt));
  auto record = [&](long n) {
    const ChainEnergies E = model.energies(s.x, s.v);
    rec.t.push_back(s.t);
    rec.molecular.push_back(E.molecular / rec.E0);
    rec.overlap.push_back(E.overlap / rec.E0);
    rec.continuum.push_back(E.continuum / rec.E0);
    rec.total.push_back(E.total() / rec.E0);
    rec.residual.push_back(model.constraint_residual(s.x));
    double dev = 0.0;
    if (reference) {
      da = model.atom_displacements(s.x);
      dr = reference->atom_displacements(sr.x);
      for (std::size_t a = 0; a < da.size() && a < dr.size(); ++a)
        if (da[a][0] < X_B) dev = std::max(dev, std::abs(da[a][1] - dr[a][1]));
    }
    rec.deviation.push_back(dev);
    rec.max_deviation = std::max(rec.max_deviation, dev);
    if (n == measure_step) {
      rec.reflected = E.molecular / rec.E0;
      rec.transmitted = E.continuum / rec.E0;
      rec.held = E.overlap / rec.E0;
      rec.absorbed = 1.0 - E.total() / rec.E0;
    }
  };
  double seconds = 0.0;
  record(0);
  for (long n = 1; n <= steps; ++n) {
    const auto t0 = Clock::now();
    lf.advance(model.system(), s);
    seconds += seconds_since(t0);
    if (reference) lf.advance(reference->system(), sr);
    rec.max_residual = std::max(rec.max_residual, model.constraint_residual(s.x));
    if (n % rs.sample_every == 0 || n == measure_step) record(n);
    for (long k : snap_steps)
      if (k == n)
        rec.snapshots.push_back(
            {s.t, model.atom_displacements(s.x), model.continuum_displacements(s.x)});
  }
  rec.seconds = seconds;
  rec.steps = steps;
  return rec;
}

nlohmann::json ChainRunRecord::summary() const {
  nlohmann::json j;
  j["initial_energy"] = E0;
  j["measure_time_tau"] = measure_time;
  j["reflected_fraction"] = reflected;
  j["transmitted_fraction"] = transmitted;
  j["held_in_overlap_fraction"] = held;
  j["absorbed_fraction"] = absorbed;
  j["max_constraint_residual_sigma"] = max_residual;
  j["max_deviation_from_full_md_sigma"] = max_deviation;
  j["steps"] = steps;
  j["integration_seconds"] = seconds;
  return j;
}

void write_chain_outputs(const ChainRunRecord& r, const std::string& dir) {
  std::ostringstream ts;
  ts << "t_tau,molecular,overlap,continuum,total,constraint_residual_sigma,"
        "deviation_from_full_md_sigma\n";
  for (std::size_t i = 0; i < r.t.size(); ++i)
    ts << fmt(r.t[i]) << ',' << fmt(r.molecular[i]) << ',' << fmt(r.overlap[i]) << ','
       << fmt(r.continuum[i]) << ',' << fmt(r.total[i]) << ',' << fmt(r.residual[i]) << ','
       << fmt(r.deviation[i]) << '\n';
  write_file_atomically(dir + "/time_series.csv", ts.str());
  std::ostringstream sn;
  sn << "t_tau,part,X_sigma,u_sigma\n";
  for (const ChainSnapshot& s : r.snapshots) {
    for (const auto& p : s.atoms)
      sn << fmt(s.t) << ",atoms," << fmt(p[0]) << ',' << fmt(p[1]) << '\n';
    for (const auto& p : s.continuum)
      sn << fmt(s.t) << ",continuum," << fmt(p[0]) << ',' << fmt(p[1]) << '\n';
  }
  write_file_atomically(dir + "/snapshots.csv", sn.str());
}

} // namespace mfstab
