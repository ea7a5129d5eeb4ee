#include "mfstab/bridging_study.hpp"

#include "mfstab/bridging_plots.hpp"
#include "mfstab/chain_scene.hpp"
#include "mfstab/io/atomic_file.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace mfstab {

void BridgingStudyOptions::validate() const {
  const std::vector<std::string> allowed{"figure7", "figure8", "energy", "spectrum", "speed"};
  if (std::find(allowed.begin(), allowed.end(), what) == allowed.end())
    throw InvalidInput("bridging '" + what +
                       "': allowed are figure7, figure8, energy, spectrum, speed");
}

namespace {

struct LoadedScene {
  ChainSettings settings;
  ChainRunSettings run;
};

class BridgingRuns {
public:
  explicit BridgingRuns(const BridgingStudyOptions& o) : o_(o) {}

  std::string run() {
    full_ = load("full_md");
    bridging_ = load("bridging");
    handshake_ = load("handshake");
    std::filesystem::create_directories(dir_ + "/data");
    if (o_.what == "figure7") return figure7();
    if (o_.what == "figure8") return figure8();
    if (o_.what == "energy") return energy();
    if (o_.what == "spectrum") return spectrum();
    return speed();
  }

private:
  const BridgingStudyOptions& o_;
  const std::string& scenes_ = o_.scenes;
  const std::string& dir_ = o_.dir;
  LoadedScene full_, bridging_, handshake_;

  LoadedScene load(const std::string& name) const {
    Scene s = Scene::from_file(scenes_ + "/chain_" + name + ".toml");
    LoadedScene l{read_chain_settings(s), read_chain_run(s)};
    s.text("run.output", "");
    s.text("scene.kind", "");
    s.integer("scene.dimension", 1, 1, 1);
    s.reject_unused();
    return l;
  }

  std::string data(const std::string& name) const { return dir_ + "/data/" + name; }

  static std::string profile_csv(const ChainSnapshot& s, double r0) {
    std::ostringstream o;
    o << "X_r0,u_sigma,part\n";
    for (const auto& p : s.atoms)
      o << fmt(p[0] / r0) << ',' << fmt(p[1]) << ",atoms\n";
    for (const auto& p : s.continuum)
      o << fmt(p[0] / r0) << ',' << fmt(p[1]) << ",continuum\n";
    return o.str();
  }

  static std::string energy_csv(const ChainRunRecord& r) {
    std::ostringstream o;
    o << "t_tau,molecular,overlap,continuum,total,deviation_sigma\n";
    for (std::size_t i = 0; i < r.t.size(); ++i)
      o << fmt(r.t[i]) << ',' << fmt(r.molecular[i]) << ',' << fmt(r.overlap[i]) << ','
        << fmt(r.continuum[i]) << ',' << fmt(r.total[i]) << ',' << fmt(r.deviation[i]) << '\n';
    return o.str();
  }

  // max |d_coupled - d_full| over the molecular region up to t_m (sigma)
  static double deviation_until_measure(const ChainRunRecord& r) {
    double d = 0.0;
    for (std::size_t i = 0; i < r.t.size(); ++i)
      if (r.t[i] <= r.measure_time + 1e-9) d = std::max(d, r.deviation[i]);
    return d;
  }

  std::string figure7() {
    std::ostringstream out;
    ChainModel model(full_.settings);
    const LeapfrogState s = model.initial_state();
    std::ostringstream o;
    o << "X_r0,u_sigma\n";
    const ChainWave& w = full_.settings.wave;
    for (const auto& p : model.atom_displacements(s.x)) {
      const double X = p[0] / model.r0();
      if (X >= w.centre - w.cut - 50 && X <= w.centre + w.cut + 50)
        o << fmt(X) << ',' << fmt(p[1]) << '\n';
    }
    write_file_atomically(data("figure7.csv"), o.str());
    figures::plot_chain_wave(data("figure7.csv"),
                             "Figure 7: initial wave, Gaussian s = " + num(w.width) +
                                 " r0 with a " + num(w.wavelength) +
                                 " r0 modulation (b = " + num(w.modulation) + ")",
                             dir_ + "/figure7");
    out << "wrote " << dir_ << "/figure7.png, .svg (data " << data("figure7.csv") << ")\n";
    return out.str();
  }

  struct Runs {
    ChainRunRecord full, bridging, handshake;
    double r0 = 1.0, X_B = 0.0, X_M = 0.0, X_H = 0.0;
  };

  Runs run_all() const {
    Runs out;
    ChainModel full(full_.settings), ref_b(full_.settings), ref_h(full_.settings);
    ChainModel bridging(bridging_.settings), handshake(handshake_.settings);
    out.full = run_chain(full, full_.run);
    out.bridging = run_chain(bridging, bridging_.run, &ref_b);
    out.handshake = run_chain(handshake, handshake_.run, &ref_h);
    out.r0 = full.r0();
    out.X_B = bridging.overlap_start() / out.r0;
    out.X_M = bridging.molecular_end() / out.r0;
    out.X_H = handshake.overlap_start() / out.r0;
    return out;
  }

  std::string figure8() {
    std::ostringstream out;
    const Runs r = run_all();
    if (r.full.snapshots.empty() || r.bridging.snapshots.empty() || r.handshake.snapshots.empty())
      throw InvalidInput("measure.snapshots is empty in the chain scenes: Figure 8 needs a time");
    const double t = r.bridging.snapshots.back().t;
    write_file_atomically(data("figure8_full_md.csv"), profile_csv(r.full.snapshots.back(), r.r0));
    write_file_atomically(data("figure8_bridging.csv"),
                          profile_csv(r.bridging.snapshots.back(), r.r0));
    write_file_atomically(data("figure8_handshake.csv"),
                          profile_csv(r.handshake.snapshots.back(), r.r0));
    figures::plot_chain_snapshots(
        {{"Figure 8(a): handshake, t = " + num(t) + " tau", data("figure8_handshake.csv"),
          data("figure8_full_md.csv"), r.X_H, r.X_M},
         {"Figure 8(b): bridging domain, t = " + num(t) + " tau", data("figure8_bridging.csv"),
          data("figure8_full_md.csv"), r.X_B, r.X_M}},
        dir_ + "/figure8");
    out << "wrote " << dir_ << "/figure8.png, .svg; reflected energy fraction: bridging "
        << fmt(r.bridging.reflected) << ", handshake " << fmt(r.handshake.reflected) << "\n";
    return out.str();
  }

  std::string energy() {
    std::ostringstream out;
    const Runs r = run_all();
    write_file_atomically(data("energy_full_md.csv"), energy_csv(r.full));
    write_file_atomically(data("energy_bridging.csv"), energy_csv(r.bridging));
    write_file_atomically(data("energy_handshake.csv"), energy_csv(r.handshake));
    figures::plot_chain_energy(
        {{"full MD chain (2001 atoms)", data("energy_full_md.csv")},
         {"handshake", data("energy_handshake.csv")},
         {"bridging domain (" + to_string(bridging_.settings.coupling.matrix) + " multipliers)",
          data("energy_bridging.csv")}},
        dir_ + "/energy");
    const double A = bridging_.settings.wave.amplitude;
    const double dev_b = deviation_until_measure(r.bridging) / A;
    const double dev_h = deviation_until_measure(r.handshake) / A;
    const double ratio = r.handshake.reflected / r.bridging.reflected;
    const std::string at = " at t = " + num(r.bridging.measure_time) + " tau";
    nlohmann::json rows = nlohmann::json::array();
    auto row = [&](const std::string& q, const std::string& unit, nlohmann::json paper, double ours,
                   const std::string& note) {
      rows.push_back(
          {{"quantity", q}, {"unit", unit}, {"paper", paper}, {"ours", ours}, {"note", note}});
    };
    row("atoms in the full MD chain", "", 2001, full_.settings.full_atoms, "");
    row("atoms in the coupled model", "", 1001, bridging_.settings.atoms, "");
    row("meshfree particles in the coupled model", "", 100, bridging_.settings.particles,
        "spacing h = " + num(bridging_.settings.spacing) + " r0, overlap " +
            num(bridging_.settings.overlap) + " h (not stated in the paper)");
    row("reflected energy fraction, bridging domain", "E/E0", nullptr, r.bridging.reflected,
        "paper Fig. 8b: spurious reflection eliminated (qualitative); acceptance < 0.02" + at);
    row("reflected energy fraction, handshake", "E/E0", nullptr, r.handshake.reflected,
        "paper Fig. 8a: high frequencies reflected, low frequency passes (qualitative)" + at);
    row("handshake / bridging reflected energy", "", nullptr, ratio, "acceptance >= 5");
    ChainSettings gaussian = full_.settings;
    gaussian.wave.modulation = 0.0;
    ChainModel low(gaussian), mixed(full_.settings);
    const LeapfrogState sl = low.initial_state(), sm = mixed.initial_state();
    const double low_share = low.energies(sl.x, sl.v).total() / mixed.energies(sm.x, sm.v).total();
    row("low-frequency share of E0 (the Gaussian without its modulation)", "E/E0", nullptr,
        low_share, "what a coupling should pass into a continuum of spacing h");
    row("energy carried into the continuum, bridging", "E/E0", nullptr, r.bridging.transmitted,
        "the low-frequency part" + at);
    row("energy absorbed by the overlap, bridging", "E/E0", nullptr, r.bridging.absorbed,
        "the high frequencies the continuum cannot carry (lumped multipliers)" + at);
    row("energy carried into the continuum, handshake", "E/E0", nullptr, r.handshake.transmitted,
        at);
    row("energy left in the molecular region, full MD reference", "E/E0", nullptr, r.full.reflected,
        "the baseline of the right-going initial velocities" + at);
    row("max |d - d_full| in the molecular region, bridging", "A", nullptr, dev_b,
        "until t_m; acceptance <= 0.02");
    row("max |d - d_full| in the molecular region, handshake", "A", nullptr, dev_h, "until t_m");
    row("max constraint residual |g| (eq. 17), bridging", "sigma", nullptr, r.bridging.max_residual,
        to_string(bridging_.settings.coupling.matrix) + " multipliers" +
            (bridging_.settings.coupling.displacement_correction ? " + displacement correction"
                                                                 : ""));
    nlohmann::json j = {{"source", "Xiao & Yang 2006, example 4.2 (Figures 7-8); ours: mfstab "
                                   "bridging energy on solver/scenes/chain_*.toml"},
                        {"rows", rows}};
    j["provenance"] = o_.provenance;
    write_file_atomically(dir_ + "/paper_numbers.json", j.dump(2) + "\n");
    out << "reflected fraction: bridging " << fmt(r.bridging.reflected) << ", handshake "
        << fmt(r.handshake.reflected) << " (ratio " << fmt(ratio) << "), full MD "
        << fmt(r.full.reflected) << at << "\ninto the continuum: bridging "
        << fmt(r.bridging.transmitted) << ", handshake " << fmt(r.handshake.transmitted)
        << " (low-frequency share of E0 " << fmt(low_share)
        << "); absorbed by the overlap (bridging) " << fmt(r.bridging.absorbed)
        << "\nmax deviation from full MD in the molecular region until t_m: bridging " << fmt(dev_b)
        << " A, handshake " << fmt(dev_h) << " A\nwrote " << dir_ << "/energy.png, .svg and "
        << dir_ << "/paper_numbers.json\n";
    return out.str();
  }

  std::string spectrum() {
    std::ostringstream out;
    struct Series {
      std::string name;
      ChainSettings settings;
    };
    std::vector<Series> series;
    auto bridging = [&](MultiplierMatrix m, double overlap) {
      ChainSettings s = bridging_.settings;
      s.coupling.matrix = m;
      s.overlap = overlap;
      return Series{"bridging " + to_string(m) + ", overlap " + num(overlap) + " h", s};
    };
    const double w = bridging_.settings.overlap;
    series.push_back(bridging(MultiplierMatrix::lumped, w));
    series.push_back(bridging(MultiplierMatrix::lumped, w / 2));
    series.push_back(bridging(MultiplierMatrix::consistent, w));
    series.push_back(bridging(MultiplierMatrix::consistent, w / 2));
    ChainSettings hs = handshake_.settings;
    hs.graded = true;
    series.push_back({"handshake, graded", hs});
    hs.graded = false;
    series.push_back({"handshake, h at once", hs});
    series.push_back({"full MD (baseline)", full_.settings});
    const std::vector<double> ks{0.03, 0.06, 0.08, 0.1, 0.12, 0.15, 0.18, 0.2, 0.22, 0.25, 0.27,
                                 0.3,  0.35, 0.4,  0.5, 0.6,  0.8,  1.0,  1.2, 1.5,  1.8,  2.1};
    ChainRunSettings rs = bridging_.run;
    rs.dt = 0.04;
    rs.snapshots.clear();
    rs.end_time = 0.0;
    rs.measure_time = 0.0;
    rs.sample_every = 100000000;
    std::ostringstream o;
    o << "k_r0";
    for (const Series& s : series)
      o << ',' << '"' << s.name << '"';
    o << '\n';
    nlohmann::json js = nlohmann::json::object();
    for (double k : ks) {
      o << fmt(k);
      for (const Series& s : series) {
        ChainSettings c = s.settings;
        ChainWave& wave = c.wave;
        wave.wavenumber = k;
        wave.amplitude = 0.005;
        wave.width = std::max(25.0, 3.0 / k);
        wave.cut = 3.0 * wave.width;
        const double X_B = (c.atoms - 1) - bridging_.settings.overlap * c.spacing; // r0
        wave.centre = X_B - wave.cut - 10.0;
        ChainModel model(c);
        const ChainRunRecord r = run_chain(model, rs);
        o << ',' << fmt(r.reflected);
        js[s.name].push_back({{"k_r0", k},
                              {"reflected", r.reflected},
                              {"transmitted", r.transmitted},
                              {"absorbed", r.absorbed}});
      }
      o << '\n';
    }
    write_file_atomically(data("spectrum.csv"), o.str());
    nlohmann::json j = {
        {"what", "reflection spectrum R(k) of single-wavenumber packets"},
        {"continuum_cutoff_k_r0", 3.14159265358979323846 / bridging_.settings.spacing},
        {"series", js}};
    j["provenance"] = o_.provenance;
    write_file_atomically(data("spectrum.json"), j.dump(2) + "\n");
    std::vector<std::string> names;
    for (const Series& s : series)
      names.push_back(s.name);
    figures::plot_reflection_spectrum(
        data("spectrum.csv"), names, 3.14159265358979323846 / bridging_.settings.spacing,
        "Reflection spectrum R(k) at the molecular-continuum coupling", dir_ + "/spectrum");
    out << "wrote " << dir_ << "/spectrum.png, .svg (data " << data("spectrum.csv") << ")\n";
    return out.str();
  }

  std::string speed() {
    std::ostringstream out;
    ChainRunSettings rs = bridging_.run;
    rs.snapshots.clear();
    rs.sample_every = 100000000;
    ChainModel full(full_.settings), bridging(bridging_.settings), handshake(handshake_.settings);
    // the fastest of three runs each, interleaved (the machine is shared)
    ChainRunRecord f, b, h;
    for (int k = 0; k < 3; ++k) {
      auto keep = [&](ChainRunRecord& best, ChainModel& m) {
        ChainModel fresh(m.settings());
        ChainRunRecord r = run_chain(fresh, rs);
        if (k == 0 || r.seconds < best.seconds) best = std::move(r);
      };
      keep(f, full);
      keep(b, bridging);
      keep(h, handshake);
    }
    nlohmann::json j = {
        {"steps", f.steps},
        {"timing", "integration only (no energy records), fastest of 3 interleaved runs"},
        {"dt_tau", rs.dt},
        {"full_md", {{"unknowns", full.num_unknowns()}, {"seconds", f.seconds}}},
        {"bridging",
         {{"unknowns", bridging.num_unknowns()},
          {"constraints", bridging.num_constraints()},
          {"seconds", b.seconds}}},
        {"handshake", {{"unknowns", handshake.num_unknowns()}, {"seconds", h.seconds}}},
        {"full_over_bridging", f.seconds / b.seconds},
        {"full_over_handshake", f.seconds / h.seconds}};
    j["provenance"] = o_.provenance;
    write_file_atomically(data("speed.json"), j.dump(2) + "\n");
    out << f.steps << " steps of dt = " << rs.dt << " tau: full MD (" << full.num_unknowns()
        << " atoms) " << fmt(f.seconds) << " s, bridging (" << bridging_.settings.atoms
        << " atoms + " << bridging_.settings.particles << " particles, "
        << bridging.num_constraints() << " constraints) " << fmt(b.seconds) << " s, handshake "
        << fmt(h.seconds) << " s; full / bridging = " << fmt(f.seconds / b.seconds)
        << ", full / handshake = " << fmt(f.seconds / h.seconds) << "\nwrote " << data("speed.json")
        << "\n";
    return out.str();
  }
};

} // namespace

BridgingStudy run_bridging_study(const BridgingStudyOptions& options) {
  options.validate();
  return BridgingStudy{BridgingRuns(options).run()};
}

} // namespace mfstab
