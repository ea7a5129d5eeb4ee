#include "mfstab/run.hpp"

#include "mfstab/arrangement.hpp"
#include "mfstab/atomic_file.hpp"
#include "mfstab/checkpoint.hpp"
#include "mfstab/eigenvalues.hpp"
#include "mfstab/leapfrog.hpp"
#include "mfstab/particle_system.hpp"
#include "mfstab/stability.hpp"
#include "mfstab/time_step.hpp"
#include "mfstab/timing.hpp"
#include "mfstab/vtk_writer.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <sstream>

namespace mfstab {

namespace {

// ---- reading the common sections --------------------------------------------------------------

DiscretisationSpec read_discretisation(const Scene& s, int dim) {
  DiscretisationSpec d;
  d.dim = dim;
  d.kernel.frame = kernel_frame_from_string(s.text("discretisation.kernel", "lagrangian"));
  d.integration = integration_from_string(s.text("discretisation.integration", "stress-points"));
  d.arrangement = arrangement_from_string(s.text("discretisation.arrangement", "centre"));
  d.kernel.weight = weight_kind_from_string(s.text("discretisation.weight", "quartic"));
  d.kernel.support_ratio = s.number("discretisation.support", 2.0);
  d.kernel.gradient = gradient_kind_from_string(s.text("discretisation.gradient", "corrected"));
  d.kernel.eulerian_support =
      eulerian_support_from_string(s.text("discretisation.eulerian_support", "fixed"));
  d.spacing = s.number("discretisation.spacing", 1e-3);
  d.density = s.number("material.density", 1000.0);
  d.kernel.validate();
  if (!(d.spacing > 0.0))
    throw InvalidInput("discretisation.spacing = " + num(d.spacing) + " m: must be > 0");
  if (!(d.density > 0.0))
    throw InvalidInput("material.density = " + num(d.density) + " kg/m^3: must be > 0");
  return d;
}

Material read_material(const Scene& s) {
  return make_material(s.text("material.name", "paper"), s.number("material.mu", 1.0) * 1e6,
                       s.number("material.lame_lambda", 1.0) * 1e6);
}

struct RunSettings {
  double end_time = 0.0, periods = 100.0, dt = 0.0, dt_safety = 0.5;
  bool force_dt = false, vtk = true;
  long output_every = 50, checkpoint_every = 5000, max_steps = 5000000, threads = 1;
  std::string output;
};

RunSettings read_run(const Scene& s, const std::string& default_output) {
  RunSettings r;
  r.end_time = s.number("run.end_time", 0.0);
  r.periods = s.number("run.periods", 100.0);
  r.dt = s.number("run.dt", 0.0);
  r.dt_safety = s.number("run.dt_safety", 0.5);
  r.force_dt = s.boolean("run.force_dt", false);
  r.vtk = s.boolean("run.vtk", true);
  r.output_every = s.integer("run.output_every", 50);
  r.checkpoint_every = s.integer("run.checkpoint_every", 5000);
  r.max_steps = s.integer("run.max_steps", 5000000);
  r.threads = s.integer("run.threads", 1);
  if (r.threads < 1 || r.threads > 256)
    throw InvalidInput("run.threads = " + std::to_string(r.threads) + ": allowed 1 to 256");
  r.output = s.text("run.output", default_output);
  if (r.end_time < 0.0)
    throw InvalidInput("run.end_time = " + num(r.end_time) + " s: must be >= 0");
  if (!(r.periods > 0.0)) throw InvalidInput("run.periods = " + num(r.periods) + ": must be > 0");
  if (r.dt < 0.0)
    throw InvalidInput("run.dt = " + num(r.dt) + " s: must be >= 0 (0: from the critical step)");
  if (!(r.dt_safety > 0.0 && r.dt_safety <= 1.0))
    throw InvalidInput("run.dt_safety = " + num(r.dt_safety) + ": allowed (0, 1]");
  if (r.output_every < 1)
    throw InvalidInput("run.output_every = " + std::to_string(r.output_every) + ": must be >= 1");
  if (r.checkpoint_every < 1)
    throw InvalidInput("run.checkpoint_every = " + std::to_string(r.checkpoint_every) +
                       ": must be >= 1");
  if (r.max_steps < 1)
    throw InvalidInput("run.max_steps = " + std::to_string(r.max_steps) + ": must be >= 1");
  return r;
}

// ---- observers: what a scene measures --------------------------------------------------------

template <int dim>
struct Observer {
  virtual ~Observer() = default;
  virtual void record(const LeapfrogState&, const ParticleSystem<dim>&) {}
  virtual bool done(const LeapfrogState&) const { return false; }
  virtual std::string csv_header() const { return ""; }
  virtual std::string csv_row(const LeapfrogState&, const ParticleSystem<dim>&) const { return ""; }
  virtual void save(Checkpoint&) const {}
  virtual void load(const Checkpoint&) {}
  virtual nlohmann::json summary() const { return nlohmann::json::object(); }
};

// RMS perturbation |x - F_box X - mean| over the particles (m).
template <int dim>
double perturbation_amplitude(const Eigen::VectorXd& x, const Eigen::VectorXd& x_hom) {
  const Eigen::Index n = x.size() / dim;
  Vec<dim> mean = Vec<dim>::Zero();
  for (Eigen::Index I = 0; I < n; ++I)
    mean += (x - x_hom).template segment<dim>(I * dim);
  mean /= double(n);
  double s = 0.0;
  for (Eigen::Index I = 0; I < n; ++I)
    s += ((x - x_hom).template segment<dim>(I * dim) - mean).squaredNorm();
  return std::sqrt(s / double(n));
}

// Least-squares slope of log(y) against t over the samples with y in [lo, hi].
std::pair<double, int> log_slope(const std::vector<double>& t, const std::vector<double>& y,
                                 double lo, double hi) {
  double st = 0, sy = 0, stt = 0, sty = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (y[i] >= lo && y[i] <= hi && y[i] > 0) {
      const double l = std::log(y[i]);
      st += t[i], sy += l, stt += t[i] * t[i], sty += t[i] * l, ++n;
    }
  if (n < 3) return {0.0, n};
  const double den = n * stt - st * st;
  return {den > 0 ? (n * sty - st * sy) / den : 0.0, n};
}

template <int dim>
struct PatchObserver : Observer<dim> {
  Eigen::VectorXd x_hom;
  double amplitude0 = 0.0, stop_amplitude = 0.0;
  std::vector<double> t, amp;
  nlohmann::json prediction;
  bool predicted_unstable = false;
  double predicted_growth = 0.0;

  void record(const LeapfrogState& s, const ParticleSystem<dim>&) override {
    t.push_back(s.t);
    amp.push_back(perturbation_amplitude<dim>(s.x, x_hom));
  }
  bool done(const LeapfrogState&) const override {
    return !amp.empty() && amp.back() > stop_amplitude;
  }
  std::string csv_header() const override { return ",perturbation_m"; }
  std::string csv_row(const LeapfrogState&, const ParticleSystem<dim>&) const override {
    return "," + fmt(amp.empty() ? 0.0 : amp.back());
  }
  void save(Checkpoint& c) const override { c.series = {t, amp}; }
  void load(const Checkpoint& c) override {
    t = c.series.at(0);
    amp = c.series.at(1);
  }
  nlohmann::json summary() const override {
    double peak = 0.0;
    for (double a : amp)
      peak = std::max(peak, a);
    // Fit the exponential phase: from 100 x the seed to a tenth of the largest amplitude reached.
    auto [slope, samples] = log_slope(t, amp, 100.0 * amplitude0, 0.1 * peak);
    const bool grew = peak > 100.0 * amplitude0;
    nlohmann::json j;
    j["prediction"] = prediction;
    j["measured"] = {{"initial_amplitude_m", amplitude0},
                     {"peak_amplitude_m", peak},
                     {"peak_over_initial", peak / amplitude0},
                     {"growth_rate_per_s", grew ? slope : 0.0},
                     {"fit_samples", samples},
                     {"behaviour", grew ? "grew" : "bounded"}};
    bool agree;
    if (predicted_unstable) {
      const double rel = std::abs(slope - predicted_growth) / predicted_growth;
      j["measured"]["relative_error_growth_rate"] = rel;
      agree = grew && samples >= 3 && rel <= 0.05;
    } else {
      agree = !grew;
    }
    j["twin_check"] = agree ? "agree" : "disagree";
    return j;
  }
};

struct BarObserver : Observer<1> {
  std::vector<double> X; // reference positions
  double x_source = 0.0, width = 0.0, length = 0.0, continuum_speed = 0.0;
  std::vector<double> t, peak;

  void record(const LeapfrogState& s, const ParticleSystem<1>&) override {
    // right-going pulse: largest velocity ahead of its last position (the pulse reflected at the
    // left end trails behind it), refined by a parabola
    const double from =
        std::max(x_source + 0.5 * width, peak.empty() ? 0.0 : peak.back() - 0.5 * width);
    int best = -1;
    for (std::size_t I = 0; I < X.size(); ++I)
      if (X[I] > from && (best < 0 || s.v(I) > s.v(best))) best = int(I);
    if (best <= 0 || best + 1 >= int(X.size())) return;
    const double ym = s.v(best - 1), y0 = s.v(best), yp = s.v(best + 1);
    const double den = ym - 2 * y0 + yp;
    const double shift = den != 0.0 ? 0.5 * (ym - yp) / den : 0.0;
    t.push_back(s.t);
    peak.push_back(X[best] + shift * (X[best + 1] - X[best]));
  }
  void save(Checkpoint& c) const override { c.series = {t, peak}; }
  void load(const Checkpoint& c) override {
    t = c.series.at(0);
    peak = c.series.at(1);
  }
  nlohmann::json summary() const override {
    // straight-line fit of the peak position while it is well inside the bar
    double st = 0, sx = 0, stt = 0, stx = 0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (peak[i] > x_source + 3 * width && peak[i] < length - 3 * width) {
        st += t[i], sx += peak[i], stt += t[i] * t[i], stx += t[i] * peak[i], ++n;
      }
    const double speed = n >= 3 ? (n * stx - st * sx) / (n * stt - st * st) : 0.0;
    return {{"measured_wave_speed_m_per_s", speed},
            {"continuum_wave_speed_m_per_s", continuum_speed},
            {"relative_error",
             continuum_speed > 0 ? std::abs(speed - continuum_speed) / continuum_speed : 0.0},
            {"fit_samples", n}};
  }
};

template <int dim>
struct PlateObserver : Observer<dim> {
  std::vector<int> pulled;
  std::vector<double> X;
  double displacement = 0.0;
  void record(const LeapfrogState& s, const ParticleSystem<dim>&) override {
    double u = 0.0;
    for (int I : pulled)
      u += s.x(dim * I) - X[I];
    displacement = pulled.empty() ? 0.0 : u / pulled.size();
  }
  std::string csv_header() const override { return ",pull_displacement_m"; }
  std::string csv_row(const LeapfrogState&, const ParticleSystem<dim>&) const override {
    return "," + fmt(displacement);
  }
  nlohmann::json summary() const override { return {{"final_pull_displacement_m", displacement}}; }
};

// ---- the integration loop -----------------------------------------------------------------------

template <int dim>
struct Setup {
  std::unique_ptr<ParticleSystem<dim>> system;
  std::unique_ptr<Observer<dim>> observer;
  LeapfrogState initial;
  double dt = 0.0, end_time = 0.0;
  nlohmann::json info;
};

template <int dim>
void write_vtk_step(const std::string& dir, long frame, const LeapfrogState& s,
                    const ParticleSystem<dim>& sys,
                    std::vector<std::pair<double, std::string>>& particle_series,
                    std::vector<std::pair<double, std::string>>& stress_series) {
  const ParticleModel<dim>& m = sys.force().model();
  const Material& mat = sys.force().material();
  auto to3 = [](const auto& v) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int a = 0; a < dim; ++a)
      p(a) = v(a);
    return p;
  };
  const auto& Fq = sys.quadrature_F();
  // per-quadrature-point fields: F (3x3), det F, Cauchy stress (3x3), energy density
  auto qp_fields = [&](const std::vector<std::size_t>& qs) {
    VtkField F{"F", 9, {}}, J{"detF", 1, {}}, S{"cauchy_stress_Pa", 9, {}},
        W{"energy_density_J_m3", 1, {}};
    for (std::size_t q : qs) {
      const Mat3 F3 = embed_in_3d<dim, double>(Fq[q]);
      const Mat3 P3 = first_piola(mat, F3);
      const Mat3 sigma = P3 * F3.transpose() / F3.determinant();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          F.values.push_back(F3(i, j)), S.values.push_back(sigma(i, j));
      J.values.push_back(F3.determinant());
      W.values.push_back(strain_energy(mat, F3));
    }
    return std::vector<VtkField>{F, J, S, W};
  };
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::size_t> particle_q(m.num_particles(), std::size_t(-1)), stress_q;
  for (std::size_t q = 0; q < m.quadrature.size(); ++q) {
    if (m.quadrature[q].is_stress_point())
      stress_q.push_back(q);
    else
      particle_q[m.quadrature[q].particle] = q;
  }
  VtkField u{"displacement_m", 3, {}}, v{"velocity_m_s", 3, {}};
  for (std::size_t I = 0; I < m.num_particles(); ++I) {
    const Vec<dim> x = s.x.template segment<dim>(I * dim);
    pts.push_back(to3(x));
    const Eigen::Vector3d d = to3(x - m.X[I]),
                          w = to3(Vec<dim>(s.v.template segment<dim>(I * dim)));
    for (int a = 0; a < 3; ++a)
      u.values.push_back(d(a)), v.values.push_back(w(a));
  }
  std::vector<VtkField> pf{u, v};
  if (std::find(particle_q.begin(), particle_q.end(), std::size_t(-1)) == particle_q.end())
    for (auto& f : qp_fields(particle_q))
      pf.push_back(f);
  char name[64];
  std::snprintf(name, sizeof name, "particles_%06ld.vtu", frame);
  write_vtu(dir + "/" + name, pts, pf);
  particle_series.emplace_back(s.t, name);
  write_pvd(dir + "/particles.pvd", particle_series);
  if (stress_q.empty()) return;
  std::vector<Eigen::Vector3d> sp;
  auto pos = [&](int J) -> Vec<dim> { return s.x.template segment<dim>(J * dim); };
  const Mat<dim> cell_now = sys.cell_deformation() * m.box.cell;
  for (std::size_t q : stress_q)
    sp.push_back(to3(sys.force().template quadrature_position<double>(q, pos, cell_now)));
  std::snprintf(name, sizeof name, "stress_points_%06ld.vtu", frame);
  write_vtu(dir + "/" + name, sp, qp_fields(stress_q));
  stress_series.emplace_back(s.t, name);
  write_pvd(dir + "/stress_points.pvd", stress_series);
}

std::string join_series(const std::vector<std::pair<double, std::string>>& s) {
  std::ostringstream o;
  o.precision(17);
  for (const auto& [t, f] : s)
    o << t << ' ' << f << '\n';
  return o.str();
}
std::vector<std::pair<double, std::string>> split_series(const std::string& text) {
  std::vector<std::pair<double, std::string>> s;
  std::istringstream in(text);
  double t;
  std::string f;
  while (in >> t >> f)
    s.emplace_back(t, f);
  return s;
}

template <int dim>
RunResult integrate(Setup<dim>& setup, const RunSettings& rs, const std::string& dir,
                    const std::string& fingerprint, const RunOptions& opt, nlohmann::json summary) {
  ParticleSystem<dim>& sys = *setup.system;
  Observer<dim>& obs = *setup.observer;
  const Leapfrog integrator(setup.dt);
  LeapfrogState s = setup.initial;
  // energy balance: E_kin + E_stored - W_ext = E0, W_ext = integral of (f_ext + R) . v dt
  double work = 0.0, power_prev = 0.0, energy0 = 0.0, max_energy_error = 0.0, energy_scale = 0.0;
  std::string csv =
      "step,time_s,kinetic_J,stored_J,external_work_J,energy_balance_J" + obs.csv_header() + "\n";
  std::vector<std::pair<double, std::string>> particle_series, stress_series;
  long frame = 0;
  const std::string ck_path = dir + "/checkpoint.bin";
  bool resumed = false;
  auto kinetic = [&](const LeapfrogState& st) {
    return 0.5 * st.v.cwiseProduct(sys.mass()).dot(st.v);
  };

  if (opt.resume && std::filesystem::exists(ck_path)) {
    const Checkpoint c = load_checkpoint(ck_path);
    if (c.fingerprint != fingerprint)
      throw InvalidInput("checkpoint '" + ck_path +
                         "' belongs to a different scene or settings; remove it "
                         "or choose another output folder");
    s.step = c.step, s.t = c.t, s.x = c.x, s.v = c.v, s.a = c.a;
    work = c.scalars.at(0), power_prev = c.scalars.at(1), energy0 = c.scalars.at(2);
    max_energy_error = c.scalars.at(3), frame = static_cast<long>(c.scalars.at(4));
    energy_scale = c.scalars.at(5);
    csv = c.texts.at(0);
    particle_series = split_series(c.texts.at(1));
    stress_series = split_series(c.texts.at(2));
    obs.load(c);
    Eigen::VectorXd a_check;
    sys.acceleration(s.t, s.x, a_check); // refresh the system's fields at x; a is kept as saved
    resumed = true;
    if (opt.log) opt.log("resumed from " + ck_path + " at step " + std::to_string(s.step));
  } else {
    integrator.start(sys, s);
    power_prev = sys.external_power(s.v);
    energy0 = kinetic(s) + sys.stored_energy();
    obs.record(s, sys);
  }
  auto save = [&]() {
    Checkpoint c;
    c.fingerprint = fingerprint;
    c.step = s.step, c.t = s.t, c.dt = setup.dt, c.x = s.x, c.v = s.v, c.a = s.a;
    c.scalars = {work, power_prev, energy0, max_energy_error, double(frame), energy_scale};
    c.texts = {csv, join_series(particle_series), join_series(stress_series)};
    obs.save(c);
    save_checkpoint(ck_path, c);
  };
  auto output = [&]() {
    const double E = kinetic(s) + sys.stored_energy() - work;
    max_energy_error = std::max(max_energy_error, std::abs(E - energy0));
    energy_scale =
        std::max({energy_scale, kinetic(s), std::abs(sys.stored_energy()), std::abs(work)});
    csv += std::to_string(s.step) + "," + fmt(s.t) + "," + fmt(kinetic(s)) + "," +
           fmt(sys.stored_energy()) + "," + fmt(work) + "," + fmt(E - energy0) +
           obs.csv_row(s, sys) + "\n";
    write_file_atomically(dir + "/time_series.csv", csv);
    if (rs.vtk) write_vtk_step<dim>(dir, frame, s, sys, particle_series, stress_series);
    ++frame;
  };
  if (!resumed) output();

  const auto t_start = Clock::now();
  double t_step = 0.0, t_out = 0.0;
  const long steps_at_start = s.step;
  const long last_step =
      std::min<long>(rs.max_steps, static_cast<long>(std::ceil(setup.end_time / setup.dt - 1e-9)));
  RunResult result;
  LeapfrogState good = s;
  while (s.step < last_step && !obs.done(s)) {
    if (opt.stop && opt.stop->load()) {
      save();
      result.status = RunResult::Status::interrupted;
      result.message = "interrupted at step " + std::to_string(s.step) + ", t = " + num(s.t) +
                       " s; checkpoint written to " + ck_path + ": run again to resume";
      summary["status"] = "interrupted";
      result.summary = summary;
      return result;
    }
    const auto t0 = Clock::now();
    good.step = s.step, good.t = s.t, good.x = s.x, good.v = s.v, good.a = s.a;
    std::string fault;
    try {
      integrator.advance(sys, s);
      if (!s.x.allFinite() || !s.a.allFinite()) {
        Eigen::Index bad = 0;
        for (; bad < s.a.size(); ++bad)
          if (!std::isfinite(s.a(bad)) || !std::isfinite(s.x(bad))) break;
        fault = "non-finite position or acceleration at particle " + std::to_string(bad / dim);
      }
    } catch (const DegenerateDiscretisation& e) {
      fault = e.what();
    }
    if (!fault.empty()) {
      result.status = RunResult::Status::fault;
      result.message = "fault at step " + std::to_string(good.step + 1) +
                       ", t = " + num(good.t + setup.dt) + " s: " + fault +
                       "; the last good state (step " + std::to_string(good.step) + ") was written";
      s = good;
      sys.acceleration(s.t, s.x, s.a);
      output();
      save();
      summary["status"] = "fault";
      summary["fault"] = result.message;
      break;
    }
    const double power = sys.external_power(s.v);
    work += 0.5 * setup.dt * (power + power_prev); // trapezoidal rule
    power_prev = power;
    obs.record(s, sys);
    t_step += seconds_since(t0);
    if (s.step % rs.output_every == 0 || s.step == last_step || obs.done(s)) {
      const auto t1 = Clock::now();
      output();
      t_out += seconds_since(t1);
    }
    if (s.step % rs.checkpoint_every == 0) save();
    if (opt.progress && s.step % 64 == 0) opt.progress(double(s.step) / double(last_step));
  }
  if (opt.progress) opt.progress(1.0);
  const double wall = seconds_since(t_start);
  const double n_particles = double(sys.force().model().num_particles());
  const long steps = s.step - steps_at_start;
  if (result.status != RunResult::Status::fault) {
    result.status = RunResult::Status::finished;
    summary["status"] = "finished";
    std::filesystem::remove(ck_path);
  }
  summary["steps"] = s.step;
  summary["final_time_s"] = s.t;
  summary["energy"] = {
      {"initial_J", energy0},
      {"largest_term_J", energy_scale},
      {"max_abs_balance_error_J", max_energy_error},
      {"relative_balance_error", energy_scale > 0.0 ? max_energy_error / energy_scale : 0.0}};
  nlohmann::json measured = obs.summary();
  for (auto it = measured.begin(); it != measured.end(); ++it)
    summary[it.key()] = it.value();
  summary["timing"] = {{"wall_s_this_session", wall},
                       {"integration_s", t_step},
                       {"output_s", t_out},
                       {"steps_this_session", steps},
                       {"particle_steps_per_s", wall > 0 ? n_particles * steps / wall : 0.0}};
  write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
  result.summary = summary;
  return result;
}

// ---- scene builders -------------------------------------------------------------------------

template <int dim>
Mat<dim> patch_deformation(const Scene& s) {
  Mat<dim> F = Mat<dim>::Identity();
  F(0, 0) = s.number("state.lambda1", 1.0);
  if constexpr (dim >= 2) F(1, 1) = s.number("state.lambda2", 1.0);
  for (int a = 0; a < dim; ++a)
    if (!(F(a, a) > 0.0))
      throw InvalidInput("state.lambda" + std::to_string(a + 1) + " = " + num(F(a, a)) +
                         ": must be positive");
  return F;
}

// dt = safety * 2 / omega_max, and at most 0.05 / growth so that an instability's growth is
// resolved (the central difference turns exp(gamma dt) into r + 1/r = 2 + (gamma dt)^2, 0.01 %
// slower here).
template <int dim>
double choose_dt(ParticleSystem<dim>& sys, const Eigen::VectorXd& x, const DiscretisationSpec& spec,
                 const RunSettings& rs, double omega_hint, double growth, nlohmann::json& info) {
  const TimeStepEstimate est = estimate_time_step<dim>(sys, x, spec.density);
  const double omega_max = std::max(est.omega_max, omega_hint);
  const double dt_crit = 2.0 / omega_max;
  info["time_step"] = {{"omega_max_power_iteration_rad_s", est.omega_max},
                       {"omega_max_dispersion_rad_s", omega_hint},
                       {"power_iterations", est.iterations},
                       {"dt_critical_s", dt_crit},
                       {"dt_cfl_s", est.dt_cfl}};
  double dt = rs.dt > 0.0 ? rs.dt : rs.dt_safety * dt_crit;
  if (rs.dt == 0.0 && growth > 0.0) dt = std::min(dt, 0.05 / growth);
  if (rs.dt > 0.0 && dt > dt_crit && !rs.force_dt)
    throw InvalidInput("run.dt = " + num(dt) + " s exceeds the critical step 2/omega_max = " +
                       num(dt_crit) + " s (omega_max = " + num(omega_max) +
                       " rad/s): the central-difference scheme would be unstable; set run.force_dt "
                       "= true to run anyway");
  info["time_step"]["dt_s"] = dt;
  return dt;
}

template <int dim>
Setup<dim> setup_patch(const Scene& s, const RunSettings& rs, nlohmann::json& info) {
  const DiscretisationSpec spec = read_discretisation(s, dim);
  const Material mat = read_material(s);
  const Mat<dim> F = patch_deformation<dim>(s);
  const long cells = s.integer("patch.cells", 8);
  const std::string kind = s.text("perturbation.kind", "bloch");
  const std::string mode = s.text("perturbation.mode", "fastest");
  const long m1 = s.integer("perturbation.m1", 1),
             m2 = dim >= 2 ? s.integer("perturbation.m2", 0) : 0;
  const double amplitude = s.number("perturbation.amplitude", 1e-9) * spec.spacing;
  const long seed = s.integer("perturbation.seed", 1);
  const double stop = s.number("run.stop_amplitude", 1e-4) * spec.spacing;
  if (cells < 2 || cells > 512)
    throw InvalidInput("patch.cells = " + std::to_string(cells) + ": allowed 2 to 512");
  if (kind != "bloch" && kind != "noise")
    throw InvalidInput("perturbation.kind = '" + kind + "': allowed are bloch, noise");
  if (mode != "fastest" && mode != "index")
    throw InvalidInput("perturbation.mode = '" + mode + "': allowed are fastest, index");
  if (!(amplitude > 0.0)) throw InvalidInput("perturbation.amplitude must be > 0");

  Setup<dim> st;
  InternalForce<dim> force(periodic_patch<dim>(spec, int(cells)), spec.kernel, mat);
  st.system = std::make_unique<ParticleSystem<dim>>(std::move(force), spec.density, F);
  auto obs = std::make_unique<PatchObserver<dim>>();
  obs->x_hom = st.system->homogeneous_positions();
  obs->stop_amplitude = stop;

  // Prediction: the zone verdict, and every wave vector the patch can carry, k = 2 pi m / (cells
  // h).
  const StateAnalyser<dim> analyser(spec, mat);
  const StateResult<dim> zone = analyser.analyse(F);
  struct Mode {
    Vec<dim> k;
    std::complex<double> mu;
    ComplexVec<dim> g;
    double growth;
  };
  std::vector<Mode> modes;
  if (zone.verdict != Verdict::degenerate) {
    const bool hermitian = spec.kernel.frame == KernelFrame::lagrangian;
    const double dk = 2.0 * M_PI / (cells * spec.spacing);
    const long lo = -(cells - 1) / 2, hi = cells / 2;
    for (long i = lo; i <= hi; ++i)
      for (long j = (dim >= 2 ? lo : 0); j <= (dim >= 2 ? hi : 0); ++j) {
        if (i == 0 && j == 0) continue;
        Vec<dim> k;
        k(0) = i * dk;
        if constexpr (dim >= 2) k(1) = j * dk;
        const ComplexMat<dim> D = analyser.matrix(F, k);
        const auto mu = small_eigenvalues<dim>(D, hermitian);
        for (const auto& m : mu) {
          const double g =
              std::sqrt(std::max(0.0, 0.5 * (std::abs(m) - m.real()) / analyser.mass()));
          modes.push_back({k, m, small_eigenvector<dim>(D, m), g});
        }
      }
  }
  Mode seeded{Vec<dim>::Zero(), 0.0, ComplexVec<dim>::Zero(), 0.0};
  if (mode == "index") {
    Vec<dim> k;
    k(0) = 2.0 * M_PI * m1 / (cells * spec.spacing);
    if constexpr (dim >= 2) k(1) = 2.0 * M_PI * m2 / (cells * spec.spacing);
    const ComplexMat<dim> D = analyser.matrix(F, k);
    const auto mu = small_eigenvalues<dim>(D, spec.kernel.frame == KernelFrame::lagrangian);
    seeded = {k, mu[0], small_eigenvector<dim>(D, mu[0]),
              std::sqrt(std::max(0.0, 0.5 * (std::abs(mu[0]) - mu[0].real()) / analyser.mass()))};
  } else if (!modes.empty()) { // fastest growing, or else the softest (smallest Re omega^2)
    seeded = modes[0];
    for (const Mode& m : modes)
      if (m.growth > seeded.growth ||
          (seeded.growth == 0.0 && m.growth == 0.0 && m.mu.real() < seeded.mu.real()))
        seeded = m;
  }
  double fastest_patch = 0.0;
  for (const Mode& m : modes)
    fastest_patch = std::max(fastest_patch, m.growth);
  const double predicted = kind == "noise" ? fastest_patch : seeded.growth;
  // unstable if that rate exceeds the verdict tolerance: |Im mu| or -Re mu above 1e-6 mu0 V0 |k|^2
  const bool unstable = predicted > 0.0 && zone.verdict == Verdict::unstable;
  obs->predicted_unstable = unstable;
  obs->predicted_growth = predicted;
  obs->prediction = {
      {"zone_verdict", to_string(zone.verdict)},
      {"zone_growth_rate_per_s", zone.growth_rate},
      {"zone_critical_k_rad_m",
       std::vector<double>(zone.k_critical.data(), zone.k_critical.data() + dim)},
      {"zone_max_omega_rad_s", zone.max_omega},
      {"patch_fastest_growth_rate_per_s", fastest_patch},
      {"seeded_k_rad_m", std::vector<double>(seeded.k.data(), seeded.k.data() + dim)},
      {"seeded_omega2_rad2_s2",
       {seeded.mu.real() / analyser.mass(), seeded.mu.imag() / analyser.mass()}},
      {"growth_rate_per_s", predicted},
      {"verdict", unstable ? "unstable" : to_string(zone.verdict)}};
  if (zone.verdict == Verdict::degenerate) obs->prediction["reason"] = zone.reason;

  // Initial state: homogeneous positions plus the perturbation, at rest.
  st.initial.x = obs->x_hom;
  st.initial.v = Eigen::VectorXd::Zero(st.initial.x.size());
  const ParticleModel<dim>& m = st.system->force().model();
  if (kind == "bloch") {
    ComplexVec<dim> g = seeded.g;
    if (g.norm() == 0.0) g(0) = 1.0;
    for (std::size_t I = 0; I < m.num_particles(); ++I) {
      const std::complex<double> phase = std::exp(std::complex<double>(0.0, seeded.k.dot(m.X[I])));
      for (int a = 0; a < dim; ++a)
        st.initial.x(I * dim + a) += amplitude * std::sqrt(2.0) * (g(a) * phase).real();
    }
  } else {
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Eigen::Index i = 0; i < st.initial.x.size(); ++i)
      st.initial.x(i) += amplitude * std::sqrt(3.0) * u(rng);
  }
  obs->amplitude0 = perturbation_amplitude<dim>(st.initial.x, obs->x_hom);

  st.dt = choose_dt<dim>(*st.system, obs->x_hom, spec, rs, zone.max_omega,
                         unstable ? predicted : 0.0, info);
  const double omega_max = 2.0 / info["time_step"]["dt_critical_s"].template get<double>();
  st.end_time = rs.end_time > 0.0
                    ? rs.end_time
                    : (unstable ? 40.0 / predicted : rs.periods * 2.0 * M_PI / omega_max);
  info["patch"] = {{"cells", cells},
                   {"particles", m.num_particles()},
                   {"quadrature_points", m.quadrature.size()}};
  st.observer = std::move(obs);
  return st;
}

Setup<1> setup_bar(const Scene& s, const RunSettings& rs, nlohmann::json& info) {
  const DiscretisationSpec spec = read_discretisation(s, 1);
  const Material mat = read_material(s);
  const long cells = s.integer("bar.cells", 400);
  const double v0 = s.number("pulse.velocity", 1e-3);
  const double width = s.number("pulse.width", 12.0) * spec.spacing;
  const double centre = s.number("pulse.centre", 0.2);
  if (cells < 20) throw InvalidInput("bar.cells = " + std::to_string(cells) + ": must be >= 20");
  if (!(width > 0.0)) throw InvalidInput("pulse.width must be > 0");
  if (!(centre > 0.0 && centre < 1.0))
    throw InvalidInput("pulse.centre = " + num(centre) + ": allowed (0, 1) of the length");
  Setup<1> st;
  InternalForce<1> force(make_chain(int(cells), spec.spacing, spec.integration, false), spec.kernel,
                         mat);
  st.system =
      std::make_unique<ParticleSystem<1>>(std::move(force), spec.density, Mat<1>::Identity());
  auto obs = std::make_unique<BarObserver>();
  const ParticleModel<1>& m = st.system->force().model();
  obs->length = cells * spec.spacing;
  obs->x_source = centre * obs->length;
  obs->width = width;
  for (const auto& X : m.X)
    obs->X.push_back(X(0));
  // small-strain uniaxial-strain wave speed c = sqrt(A_1111(I) / rho0)
  obs->continuum_speed = std::sqrt(tangent_moduli(mat, Mat3::Identity(), 1)(0, 0) / spec.density);
  st.initial.x = st.system->homogeneous_positions();
  st.initial.v.resize(st.initial.x.size());
  for (std::size_t I = 0; I < m.num_particles(); ++I) {
    const double z = (m.X[I](0) - obs->x_source) / width;
    st.initial.v(I) = v0 * std::exp(-z * z);
  }
  st.dt = choose_dt<1>(*st.system, st.initial.x, spec, rs, 0.0, 0.0, info);
  st.end_time = rs.end_time > 0.0 ? rs.end_time : 0.6 * obs->length / obs->continuum_speed;
  info["bar"] = {{"cells", cells}, {"length_m", obs->length}};
  st.observer = std::move(obs);
  return st;
}

// A plate (2D) or block (3D) with symmetry planes X_a = 0 for a >= 1 and on the left face, pulled
// or loaded on the right face X_1 = L.
template <int dim>
Setup<dim> setup_plate(const Scene& s, const RunSettings& rs, nlohmann::json& info) {
  const DiscretisationSpec spec = read_discretisation(s, dim);
  const Material mat = read_material(s);
  const long n1 = s.integer("plate.cells1", 20), n2 = s.integer("plate.cells2", 10);
  const long n3 = dim == 3 ? s.integer("plate.cells3", 4) : 1;
  const double pull = s.number("plate.pull_velocity", 0.05);
  const double traction = s.number("plate.traction", 0.0) * 1e6;
  const double ramp = s.number("plate.ramp_time", 2e-4);
  if (n1 < 2 || n2 < 2 || n3 < 1)
    throw InvalidInput("plate.cells1, plate.cells2 must be >= 2 (plate.cells3 >= 1)");
  Setup<dim> st;
  ParticleModel<dim> model;
  if constexpr (dim == 2)
    model = make_lattice(spec.arrangement, int(n1), int(n2), spec.spacing, spec.integration, false);
  else
    model = make_cubic_lattice(int(n1), int(n2), int(n3), spec.spacing, spec.integration, false);
  st.system = std::make_unique<ParticleSystem<dim>>(
      InternalForce<dim>(std::move(model), spec.kernel, mat), spec.density, Mat<dim>::Identity());
  const ParticleModel<dim>& m = st.system->force().model();
  const double h = spec.spacing, L = n1 * h;
  std::array<VelocityCondition, dim> planes; // symmetry plane X_a = 0 holds component a
  VelocityCondition right;
  right.component = 0;
  right.value = pull;
  right.ramp_time = ramp;
  auto obs = std::make_unique<PlateObserver<dim>>();
  for (int a = 0; a < dim; ++a)
    planes[a].component = a;
  for (std::size_t I = 0; I < m.num_particles(); ++I) {
    const Vec<dim>& X = m.X[I];
    obs->X.push_back(X(0));
    for (int a = 0; a < dim; ++a)
      if (X(a) < 1e-9 * h) planes[a].particles.push_back(int(I));
    if (X(0) > L - 1e-9 * h) right.particles.push_back(int(I)), obs->pulled.push_back(int(I));
  }
  for (auto& p : planes)
    st.system->add_velocity_condition(p);
  if (traction != 0.0) { // traction times each particle's tributary face area (length in 2D)
    for (int I : right.particles) {
      double area = 1.0;
      for (int a = 1; a < dim; ++a) {
        const double ext = (a == 1 ? n2 : n3) * h, y = m.X[I](a);
        area *= (y < 1e-9 * h || y > ext - 1e-9 * h) ? 0.5 * h : h;
      }
      NodalLoad l;
      l.component = 0;
      l.particles = {I};
      l.value = traction * area;
      l.ramp_time = ramp;
      st.system->add_load(l);
    }
  } else {
    st.system->add_velocity_condition(right);
  }
  st.initial.x = st.system->homogeneous_positions();
  st.initial.v = Eigen::VectorXd::Zero(st.initial.x.size());
  st.dt = choose_dt<dim>(*st.system, st.initial.x, spec, rs, 0.0, 0.0, info);
  st.end_time = rs.end_time > 0.0 ? rs.end_time : 4.0 * ramp;
  info["plate"] = {{"cells", dim == 2 ? std::vector<long>{n1, n2} : std::vector<long>{n1, n2, n3}},
                   {"particles", m.num_particles()},
                   {"loading", traction != 0.0 ? "traction" : "prescribed velocity"}};
  st.observer = std::move(obs);
  return st;
}

template <int dim>
RunResult finish(Setup<dim> setup, const Scene& scene, const RunSettings& rs, const RunOptions& opt,
                 nlohmann::json info) {
  scene.reject_unused();
  std::string fingerprint;
  for (const auto& [k, v] : scene.used())
    fingerprint += k + "=" + v + ";";
  info["scene_values"] = scene.used();
  info["time_step"]["end_time_s"] = setup.end_time;
  if (opt.dry_run) {
    RunResult r;
    r.status = RunResult::Status::dry_run;
    r.summary = info;
    return r;
  }
  const std::string dir = opt.output_dir.empty() ? rs.output : opt.output_dir;
  std::filesystem::create_directories(dir);
  info["output_dir"] = dir;
  return integrate<dim>(setup, rs, dir, fingerprint, opt, info);
}

} // namespace

SceneSystem2D scene_system_2d(Scene scene) {
  const std::string kind = scene.text("scene.kind", "");
  const long dim = scene.integer("scene.dimension", 2);
  if (dim != 2 || (kind != "periodic_patch" && kind != "plate"))
    throw InvalidInput("scene " + scene.name() + " (kind '" + kind + "', dimension " +
                       std::to_string(dim) + "): modes take 2D periodic_patch or plate scenes");
  const RunSettings rs = read_run(scene, "out");
  nlohmann::json info;
  Setup<2> st = kind == "plate" ? setup_plate<2>(scene, rs, info) : setup_patch<2>(scene, rs, info);
  scene.reject_unused();
  SceneSystem2D out;
  out.density = scene.number("material.density", 1000.0);
  out.x = st.system->homogeneous_positions(); // the unperturbed state
  out.system = std::move(st.system);
  return out;
}

RunResult run_scene(Scene scene, const RunOptions& opt) {
  const std::string kind = scene.text("scene.kind", "");
  const long dim = scene.integer("scene.dimension", kind == "bar" ? 1 : 2);
  std::string stem = std::filesystem::path(scene.name()).stem().string();
  if (stem.empty() || stem[0] == '<') stem = kind;
  const RunSettings rs = read_run(scene, "out/" + stem);
  nlohmann::json info;
  info["scene"] = {{"file", scene.name()}, {"kind", kind}, {"dimension", dim}};
  // (each setup fills `info` before finish() takes it)
  if (kind == "periodic_patch") {
    if (dim == 1) {
      Setup<1> st = setup_patch<1>(scene, rs, info);
      return finish<1>(std::move(st), scene, rs, opt, info);
    }
    if (dim == 2) {
      Setup<2> st = setup_patch<2>(scene, rs, info);
      return finish<2>(std::move(st), scene, rs, opt, info);
    }
    throw InvalidInput("scene.dimension = " + std::to_string(dim) +
                       " for periodic_patch: allowed 1, 2");
  }
  if (kind == "bar") {
    if (dim != 1)
      throw InvalidInput("scene.dimension = " + std::to_string(dim) + " for bar: allowed 1");
    Setup<1> st = setup_bar(scene, rs, info);
    return finish<1>(std::move(st), scene, rs, opt, info);
  }
  if (kind == "plate") {
    if (dim == 2) {
      Setup<2> st = setup_plate<2>(scene, rs, info);
      return finish<2>(std::move(st), scene, rs, opt, info);
    }
    if (dim == 3) {
      Setup<3> st = setup_plate<3>(scene, rs, info);
      return finish<3>(std::move(st), scene, rs, opt, info);
    }
    throw InvalidInput("scene.dimension = " + std::to_string(dim) +
                       " for plate: allowed 2, 3 (a block)");
  }
  throw InvalidInput("scene.kind = '" + kind + "': allowed are periodic_patch, bar, plate");
}

} // namespace mfstab
