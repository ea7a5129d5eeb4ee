#include "mfstab/audit.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/io/vtk_reader.hpp"
#include "mfstab/io/vtk_writer.hpp"
#include "mfstab/run.hpp"
#include "mfstab/scene_settings.hpp"
#include "mfstab/stability_map.hpp"
#include "mfstab/timing.hpp"

#include <Eigen/Eigenvalues>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mfstab {

namespace fs = std::filesystem;

void AuditOptions::validate() const {
  if (!(std::isfinite(tolerance) && tolerance >= 1e-8 && tolerance <= 0.1))
    throw InvalidInput("audit tolerance = " + num(tolerance) +
                       ": allowed 1e-8 to 0.1 (on the entries of F)");
  if (threads < 0)
    throw InvalidInput("audit threads = " + std::to_string(threads) + ": must be >= 0");
  stability.validate();
}

int verdict_code(Verdict v) {
  switch (v) {
  case Verdict::stable:
    return 0;
  case Verdict::neutral:
    return 1;
  case Verdict::unstable:
    return 2;
  case Verdict::degenerate:
    return 3;
  }
  return 3;
}

namespace {

Verdict verdict_from_code(int c, const std::string& where) {
  switch (c) {
  case 0:
    return Verdict::stable;
  case 1:
    return Verdict::neutral;
  case 2:
    return Verdict::unstable;
  case 3:
    return Verdict::degenerate;
  }
  throw InvalidInput(where + ": verdict code " + std::to_string(c) + ", allowed 0 to 3");
}

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

} // namespace

FailOn fail_on_from_string(const std::string& name) {
  if (name == "unstable") return FailOn::unstable;
  if (name == "neutral") return FailOn::neutral;
  if (name == "never" || name.empty()) return FailOn::never;
  throw InvalidInput("--fail-on '" + name + "': allowed unstable, neutral");
}

bool fails(const AuditedState& s, FailOn f) {
  if (f == FailOn::never) return false;
  if (s.method_only_unstable()) return true;
  return f == FailOn::neutral && s.method_only_neutral();
}

// ---- StateAuditor -------------------------------------------------------------------------------

template <int dim>
StateAuditor<dim>::StateAuditor(const DiscretisationSpec& spec, const Material& material,
                                AuditOptions options)
    : analyser_(spec, material, options.stability), material_(material), density_(spec.density),
      options_(std::move(options)) {
  options_.validate();
  // the material by name, moduli and its energy at two fixed states (any parameter changes them)
  Mat3 Fa, Fb;
  Fa << 1.1, 0.05, 0.0, 0.02, 0.95, 0.0, 0.0, 0.0, 1.03;
  Fb << 0.9, -0.1, 0.01, 0.0, 1.2, 0.0, 0.03, 0.0, 0.97;
  const StabilityOptions& o = options_.stability;
  key_ =
      "dim=" + std::to_string(dim) + ";kernel=" + to_string(spec.kernel.frame) +
      ";integration=" + to_string(spec.integration) +
      ";arrangement=" + to_string(spec.arrangement) + ";weight=" + to_string(spec.kernel.weight) +
      ";support=" + exact(spec.kernel.support_ratio) +
      ";gradient=" + to_string(spec.kernel.gradient) +
      ";eulerian_support=" + to_string(spec.kernel.eulerian_support) +
      ";stabilisation=" + exact(spec.kernel.stabilisation) + ";spacing=" + exact(spec.spacing) +
      ";density=" + exact(spec.density) + ";material=" + material_name(material) +
      ";mu=" + exact(shear_modulus(material)) + ";lambda=" + exact(lame_lambda(material)) +
      ";psi_a=" + exact(strain_energy(material, Fa)) +
      ";psi_b=" + exact(strain_energy(material, Fb)) + ";k_samples=" + std::to_string(o.k_samples) +
      ";zero_tolerance=" + exact(o.zero_tolerance) + ";imag_tolerance=" + exact(o.imag_tolerance) +
      ";refine=" + std::to_string(o.refine) + ";refine_margin=" + exact(o.refine_margin) +
      ";fast_path=" + std::to_string(o.fast_path) +
      ";use_symmetry=" + std::to_string(o.use_symmetry) + ";tolerance=" + exact(options_.tolerance);
}

template <int dim>
AuditedState StateAuditor<dim>::analyse(const Mat<dim>& F) const {
  const StateResult<dim> r = analyser_.analyse(F);
  AuditedState s;
  s.verdict = r.verdict;
  s.growth_rate = r.growth_rate;
  s.min_normalised = r.min_normalised;
  s.reason = r.reason;
  for (int a = 0; a < dim; ++a)
    s.k_critical(a) = r.k_critical(a);
  s.material = exact_state<dim>(material_, density_, F).verdict;
  return s;
}

template <int dim>
std::vector<int> StateAuditor<dim>::audit(const std::vector<Mat<dim>>& F) {
  std::vector<int> cluster(F.size());
  std::vector<Key> fresh;
  const double tol = options_.tolerance;
  for (std::size_t p = 0; p < F.size(); ++p) {
    if (!F[p].allFinite() || !(F[p].determinant() > 0.0))
      throw InvalidInput("point " + std::to_string(p) + ": det F = " + num(F[p].determinant()) +
                         " (F must be finite with det F > 0)");
    Key key{};
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j) {
        const double q = F[p](i, j) / tol;
        if (std::abs(q) > 1e15)
          throw InvalidInput("point " + std::to_string(p) + ": F entry " + num(F[p](i, j)) +
                             " too large for the clustering tolerance " + num(tol));
        key[i * dim + j] = std::lround(q);
      }
    if (const auto known = index_.find(key); known != index_.end()) { // most points
      cluster[p] = known->second;
      continue;
    }
    cluster[p] = int(centres_.size());
    index_.emplace(key, cluster[p]);
    Mat<dim> c;
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j)
        c(i, j) = double(key[i * dim + j]) * tol;
    centres_.push_back(c);
    const auto hit = cached_.find(key);
    if (hit != cached_.end()) {
      states_.push_back(hit->second);
      ++from_cache_;
    } else {
      states_.emplace_back();
      fresh.push_back(key);
    }
  }
  if (!fresh.empty()) {
    const auto t0 = Clock::now();
    std::vector<AuditedState> results(fresh.size());
    std::vector<int> ids(fresh.size());
    for (std::size_t f = 0; f < fresh.size(); ++f)
      ids[f] = index_.at(fresh[f]);
    parallel_for(int(fresh.size()), options_.threads,
                 [&](int f) { results[f] = analyse(centres_[ids[f]]); });
    for (std::size_t f = 0; f < fresh.size(); ++f) {
      states_[ids[f]] = results[f];
      cached_[fresh[f]] = results[f];
    }
    analysed_ += long(fresh.size());
    seconds_ += seconds_since(t0);
  }
  return cluster;
}

// The cache file: a text line naming the format, then little-endian binary: the key's length and
// bytes, the tolerance, the number of states, and per state its rounded F (dim^2 int64), the two
// verdict codes (one byte each), growth rate, min normalised Re(mu), k (3 doubles) and the length
// and bytes of the degenerate reason. Binary because a run's audit holds thousands of states and
// the cache is read and written on every audit.
namespace {

constexpr const char* cache_format = "mfstab audit cache 2\n";

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

struct CacheReader {
  const std::string& bytes;
  const std::string& path;
  std::size_t at = 0;
  template <class T>
  T get() {
    T v;
    if (bytes.size() - at < sizeof v) fail();
    std::memcpy(&v, bytes.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::string text(std::size_t n) {
    if (bytes.size() - at < n) fail();
    at += n;
    return bytes.substr(at - n, n);
  }
  [[noreturn]] void fail() const {
    throw InvalidInput(path + ": a truncated or damaged audit cache; delete it to start afresh");
  }
};

} // namespace

template <int dim>
bool StateAuditor<dim>::load_cache(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  const std::string head(cache_format);
  if (bytes.compare(0, head.size(), head) != 0) {
    if (bytes.rfind("{", 0) == 0) return false; // the JSON cache of earlier versions: analyse again
    throw InvalidInput(path + ": not an audit cache (no '" + head.substr(0, head.size() - 1) +
                       "' line); delete it to start afresh");
  }
  CacheReader r{bytes, path, head.size()};
  const auto key_size = r.get<std::uint64_t>();
  if (key_size > bytes.size()) r.fail();
  if (r.text(key_size) != key_) return false;
  r.get<double>(); // the tolerance, part of the key
  const auto count = r.get<std::uint64_t>();
  if (count > bytes.size()) r.fail();
  for (std::uint64_t e = 0; e < count; ++e) {
    Key c{};
    for (long& x : c)
      x = long(r.get<std::int64_t>());
    AuditedState s;
    s.verdict = verdict_from_code(r.get<std::uint8_t>(), path);
    s.material = verdict_from_code(r.get<std::uint8_t>(), path);
    s.growth_rate = r.get<double>();
    s.min_normalised = r.get<double>();
    for (int a = 0; a < 3; ++a)
      s.k_critical(a) = r.get<double>();
    const auto reason_size = r.get<std::uint32_t>();
    s.reason = r.text(reason_size);
    cached_[c] = s;
  }
  if (r.at != bytes.size()) r.fail();
  return true;
}

template <int dim>
void StateAuditor<dim>::save_cache(const std::string& path) const {
  std::string out(cache_format);
  put(out, std::uint64_t(key_.size()));
  out += key_;
  put(out, options_.tolerance);
  put(out, std::uint64_t(cached_.size()));
  for (const auto& [c, s] : cached_) {
    for (const long x : c)
      put(out, std::int64_t(x));
    put(out, std::uint8_t(verdict_code(s.verdict)));
    put(out, std::uint8_t(verdict_code(s.material)));
    put(out, s.growth_rate);
    put(out, s.min_normalised);
    for (int a = 0; a < 3; ++a)
      put(out, double(s.k_critical(a)));
    put(out, std::uint32_t(s.reason.size()));
    out += s.reason;
  }
  write_file_atomically(path, out);
}

template class StateAuditor<1>;
template class StateAuditor<2>;
template class StateAuditor<3>;

// ---- a dimension-erased auditor ------------------------------------------------------------------

namespace detail {

class AnyAuditor {
public:
  virtual ~AnyAuditor() = default;
  /// Clusters of F (embedded 3x3); the states and centres by cluster.
  virtual std::vector<int> audit(const std::vector<Mat3>& F) = 0;
  virtual const AuditedState& state(int c) const = 0;
  virtual Mat3 centre(int c) const = 0;
  virtual int clusters() const = 0;
  virtual long analysed() const = 0;
  virtual long from_cache() const = 0;
  virtual double seconds() const = 0;
  virtual bool load_cache(const std::string& path) = 0;
  virtual void save_cache(const std::string& path) const = 0;
};

template <int dim>
class AuditorOf final : public AnyAuditor {
public:
  AuditorOf(const DiscretisationSpec& spec, const Material& m, const AuditOptions& o)
      : a_(spec, m, o) {}
  std::vector<int> audit(const std::vector<Mat3>& F) override {
    std::vector<Mat<dim>> f;
    f.reserve(F.size());
    for (const Mat3& x : F)
      f.push_back(x.topLeftCorner<dim, dim>());
    return a_.audit(f);
  }
  const AuditedState& state(int c) const override { return a_.state(c); }
  Mat3 centre(int c) const override { return embed_in_3d<dim, double>(a_.centre(c)); }
  int clusters() const override { return a_.clusters(); }
  long analysed() const override { return a_.analysed(); }
  long from_cache() const override { return a_.from_cache(); }
  double seconds() const override { return a_.analysis_seconds(); }
  bool load_cache(const std::string& path) override { return a_.load_cache(path); }
  void save_cache(const std::string& path) const override { a_.save_cache(path); }

private:
  StateAuditor<dim> a_;
};

std::shared_ptr<AnyAuditor> make_auditor(int dim, const DiscretisationSpec& spec, const Material& m,
                                         const AuditOptions& o) {
  if (dim == 1) return std::make_shared<AuditorOf<1>>(spec, m, o);
  if (dim == 2) return std::make_shared<AuditorOf<2>>(spec, m, o);
  if (dim == 3) return std::make_shared<AuditorOf<3>>(spec, m, o);
  throw InvalidInput("scene.dimension = " + std::to_string(dim) + ": allowed 1, 2, 3");
}

} // namespace detail

bool RunAudit::failed(FailOn f) const {
  for (const AuditSample& s : samples)
    if (fails(s.state, f)) return true;
  return false;
}

// ---- shared pieces ------------------------------------------------------------------------------

namespace {

nlohmann::json matrix_json(const Mat3& F, int dim) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < dim; ++i) {
    nlohmann::json r = nlohmann::json::array();
    for (int j = 0; j < dim; ++j)
      r.push_back(F(i, j));
    rows.push_back(r);
  }
  return rows;
}

nlohmann::json vector_json(const Vec3& v, int dim) {
  nlohmann::json r = nlohmann::json::array();
  for (int a = 0; a < dim; ++a)
    r.push_back(v(a));
  return r;
}

/// The principal stretches of the in-plane part of F in the lattice axes: the square roots of the
/// eigenvalues of C = F^T F (2x2), lambda1 the one whose principal direction is closer to X1.
std::pair<double, double> principal_stretches(const Mat3& F, int dim) {
  if (dim == 1) return {F(0, 0), 1.0};
  const Mat<2> f = F.topLeftCorner<2, 2>();
  Eigen::SelfAdjointEigenSolver<Mat<2>> es(f.transpose() * f);
  const Vec<2> l = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const bool first_along_x = std::abs(es.eigenvectors()(0, 0)) >= std::abs(es.eigenvectors()(0, 1));
  return first_along_x ? std::make_pair(l(0), l(1)) : std::make_pair(l(1), l(0));
}

nlohmann::json where_json(const AuditSample& s, long point, const Eigen::Vector3d& x, int dim,
                          double dt) {
  return {{"frame", s.frame},
          {"time_s", s.time},
          {"point", point},
          {"position_m", vector_json(x, dim)},
          {"F", matrix_json(s.F, dim)},
          {"verdict", to_string(s.state.verdict)},
          {"material_verdict", to_string(s.state.material)},
          {"growth_rate_1_s", s.state.growth_rate},
          {"e_foldings_per_step", s.state.growth_rate * dt},
          {"critical_k_rad_m", vector_json(s.state.k_critical, dim)}};
}

std::vector<std::pair<std::string, double>> legend() {
  return {{"verdict_0_stable", 0},
          {"verdict_1_neutral", 1},
          {"verdict_2_unstable", 2},
          {"verdict_3_degenerate", 3},
          {"method_only_1_unstable_discretisation_stable_material", 1}};
}

const char* verdict_names[] = {"stable", "neutral", "unstable", "degenerate"};

/// The scene of the recorded "section.key" -> value strings (summary.json's scene_values).
Scene scene_from_values(const nlohmann::json& values, const std::string& where) {
  Scene s = Scene::from_string("", where);
  try {
    for (auto it = values.begin(); it != values.end(); ++it)
      s.set(it.key() + "=" + it.value().get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(where + ": scene_values must map keys to strings (" + e.what() + ")");
  }
  return s;
}

/// The [audit] keys of a scene.
struct AuditKeys {
  long every = 0;
  std::string lambda1, lambda2, lambda3;
  std::vector<std::vector<double>> states;
};

AuditKeys read_audit_keys(Scene& scene) {
  AuditKeys k;
  k.every = scene.integer("audit.every", 0, 0, 1000000000L);
  k.lambda1 = scene.text("audit.lambda1", "");
  k.lambda2 = scene.text("audit.lambda2", "");
  k.lambda3 = scene.text("audit.lambda3", "");
  // states: "[[F11, F12, F21, F22], ...]", a string holding the rows of F
  const std::string text = scene.text("audit.states", "");
  if (!text.empty()) {
    std::vector<double> row;
    int depth = 0;
    std::string number;
    auto flush = [&] {
      if (number.empty()) return;
      char* end = nullptr;
      const double v = std::strtod(number.c_str(), &end);
      if (*end || !std::isfinite(v))
        throw InvalidInput("audit.states: '" + number + "' is not a finite number");
      row.push_back(v);
      number.clear();
    };
    for (char c : text) {
      if (c == '[') {
        ++depth;
      } else if (c == ']') {
        flush();
        if (depth == 2) k.states.push_back(row), row.clear();
        --depth;
      } else if (c == ',' || c == ' ') {
        flush();
      } else {
        number += c;
      }
    }
    if (k.states.empty())
      throw InvalidInput("audit.states = '" + text +
                         "': expected [[F11, F12, F21, F22], ...] (row-major, dim x dim each)");
  }
  return k;
}

/// Throws InvalidInput when the scene file (with the recorded overrides) no longer gives the
/// values the run used.
void check_scene_unchanged(const nlohmann::json& scene_info, const nlohmann::json& values,
                           const std::string& folder) {
  std::string file = scene_info.value("absolute_path", scene_info.value("file", std::string()));
  if (file.empty() || file[0] == '<') return; // a scene given as text: nothing to compare
  if (!fs::exists(file))
    throw InvalidInput("the scene file '" + file + "' of the run in '" + folder +
                       "' is missing: restore it (the audit checks that the run still matches it)");
  Scene scene = Scene::from_file(file);
  for (const auto& o : scene_info.value("overrides", std::vector<std::string>{}))
    scene.set(o);
  read_audit_keys(scene);
  RunOptions dry;
  dry.dry_run = true;
  const RunResult r = run_scene(std::move(scene), dry);
  const nlohmann::json& now = r.summary.at("scene_values");
  for (auto it = values.begin(); it != values.end(); ++it) {
    if (it.key() == "run.output") continue; // may be replaced by --output
    const std::string then = it.value().get<std::string>();
    const std::string current =
        now.contains(it.key()) ? now.at(it.key()).get<std::string>() : "(absent)";
    if (current != then)
      throw InvalidInput("the scene file '" + file + "' changed since the run in '" + folder +
                         "': " + it.key() + " = " + current + ", the run used " + then +
                         " (audit the run with the scene it ran, or run it again)");
  }
}

/// Per-frame statistics of one audited frame.
struct FrameStats {
  long count[4] = {0, 0, 0, 0};
  double volume[4] = {0, 0, 0, 0};
  long method_only_unstable = 0, method_only_neutral = 0, material_unstable = 0;
  double max_growth = 0.0;
};

nlohmann::json stats_json(const FrameStats& st, double total_volume, long frame, double t,
                          long points, double dt) {
  nlohmann::json count, fraction;
  for (int v = 0; v < 4; ++v) {
    count[verdict_names[v]] = st.count[v];
    fraction[verdict_names[v]] = total_volume > 0 ? st.volume[v] / total_volume : 0.0;
  }
  return {{"frame", frame},
          {"time_s", t},
          {"points", points},
          {"count", count},
          {"volume_fraction", fraction},
          {"method_only_unstable", st.method_only_unstable},
          {"method_only_neutral", st.method_only_neutral},
          {"material_unstable", st.material_unstable},
          {"max_growth_rate_1_s", st.max_growth},
          {"max_e_foldings_per_step", st.max_growth * dt}};
}

/// One frame through the auditor: per-point clusters, statistics, and one sample per cluster.
struct FrameAudit {
  std::vector<int> cluster;
  FrameStats stats;
  std::vector<AuditSample> samples;
  double total_volume = 0.0;
};

FrameAudit audit_frame(detail::AnyAuditor& auditor, const std::vector<Mat3>& F,
                       const std::vector<double>& volume, long frame, double t) {
  FrameAudit fa;
  fa.cluster = auditor.audit(F);
  std::vector<long> sample_of(std::size_t(auditor.clusters()), -1); // cluster -> its sample
  for (std::size_t p = 0; p < F.size(); ++p) {
    const int c = fa.cluster[p];
    const AuditedState& s = auditor.state(c);
    const int v = verdict_code(s.verdict);
    fa.stats.count[v] += 1;
    fa.stats.volume[v] += volume[p];
    fa.total_volume += volume[p];
    fa.stats.method_only_unstable += s.method_only_unstable();
    fa.stats.method_only_neutral += s.method_only_neutral();
    fa.stats.material_unstable += !in_stable_domain(s.material);
    fa.stats.max_growth = std::max(fa.stats.max_growth, s.growth_rate);
    long& slot = sample_of[std::size_t(c)];
    if (slot < 0) {
      slot = long(fa.samples.size());
      AuditSample a;
      a.time = t;
      a.frame = frame;
      a.F = auditor.centre(c);
      a.state = s;
      fa.samples.push_back(a);
    }
    fa.samples[std::size_t(slot)].points += 1;
    fa.samples[std::size_t(slot)].volume_fraction += volume[p];
  }
  for (AuditSample& a : fa.samples)
    a.volume_fraction = fa.total_volume > 0 ? a.volume_fraction / fa.total_volume : 0.0;
  return fa;
}

std::string states_csv(const std::vector<AuditSample>& samples, int dim, double dt) {
  std::string s =
      "time_s,frame,lambda1,lambda2,verdict,material_verdict,method_only,growth_rate_1_s,"
      "e_foldings_per_step,points,volume_fraction,F11,F12,F13,F21,F22,F23,F31,F32,F33\n";
  s.reserve(s.size() + samples.size() * 160);
  char buf[40];
  auto number = [&](double v) { // 12 digits, as fmt(); straight into the table
    s.append(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 12).ptr);
    s.push_back(',');
  };
  auto integer = [&](long v) {
    s.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    s.push_back(',');
  };
  for (const AuditSample& a : samples) {
    const auto [l1, l2] = principal_stretches(a.F, dim);
    number(a.time);
    integer(a.frame);
    number(l1);
    number(l2);
    ((s += to_string(a.state.verdict)) += ',') += to_string(a.state.material);
    s.push_back(',');
    integer(a.state.method_only_unstable() ? 1 : 0);
    number(a.state.growth_rate);
    number(a.state.growth_rate * dt);
    integer(a.points);
    number(a.volume_fraction);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        number(a.F(i, j));
    s.back() = '\n';
  }
  return s;
}

nlohmann::json discretisation_json(const DiscretisationSpec& s, const Material& m) {
  nlohmann::json j = discretisation_json(s);
  j["material"] = material_name(m);
  return j;
}

} // namespace

// ---- the audit of a run -------------------------------------------------------------------------

RunAudit audit_run(const std::string& folder, const AuditOptions& options) {
  options.validate();
  const auto t_start = Clock::now();
  const std::string summary_path = folder + "/summary.json";
  if (!fs::is_directory(folder)) throw InvalidInput("run folder '" + folder + "' does not exist");
  if (!fs::exists(summary_path))
    throw InvalidInput("'" + folder + "' is not a run of mfstab run: it holds no summary.json");
  nlohmann::json summary;
  {
    std::ifstream in(summary_path);
    try {
      in >> summary;
    } catch (const nlohmann::json::exception& e) {
      throw InvalidInput(summary_path + ": not valid JSON (" + e.what() + ")");
    }
  }
  RunAudit out;
  nlohmann::json values;
  double dt = 0.0;
  try {
    out.dim = summary.at("scene").at("dimension").get<int>();
    values = summary.at("scene_values");
    dt = summary.at("time_step").at("dt_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(summary_path + ": not the summary of a run (" + e.what() + ")");
  }
  if (!(std::isfinite(dt) && dt > 0.0))
    throw InvalidInput(summary_path + ": time_step.dt_s = " + num(dt) + ", expected > 0");
  check_scene_unchanged(summary.at("scene"), values, folder);
  Scene recorded = scene_from_values(values, summary_path);
  out.spec = read_discretisation(recorded, out.dim);
  out.material = read_material(recorded);

  // the frames carrying F: particles (nodal integration, or particles that are quadrature points
  // beside the stress points) and stress points, listed with the same times
  std::vector<std::string> pvds;
  for (const char* name : {"/particles.pvd", "/stress_points.pvd"})
    if (fs::exists(folder + name)) pvds.push_back(folder + name);
  if (pvds.empty())
    throw InvalidInput("run '" + folder +
                       "' has no frames: particles.pvd and stress_points.pvd are missing (was "
                       "run.vtk false?)");
  std::vector<std::vector<std::pair<double, std::string>>> series_in;
  for (const std::string& p : pvds)
    series_in.push_back(read_pvd(p));
  const auto& frames = series_in.front();
  if (frames.empty()) throw InvalidInput(pvds.front() + ": no frames listed");
  for (std::size_t i = 1; i < series_in.size(); ++i)
    if (series_in[i].size() != frames.size())
      throw InvalidInput(pvds[i] + " lists " + std::to_string(series_in[i].size()) + " frames, " +
                         pvds.front() + " " + std::to_string(frames.size()));

  auto auditor = detail::make_auditor(out.dim, out.spec, out.material, options);
  const std::string cache_path = folder + "/audit_cache.bin";
  auto t_cache0 = Clock::now();
  if (options.cache) auditor->load_cache(cache_path);
  double t_cache = seconds_since(t_cache0);

  const fs::path tmp = fs::path(folder) / ".audit-partial";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  double t_read = 0.0, t_write = 0.0;
  nlohmann::json frame_rows = nlohmann::json::array(), first_left, first_method, worst;
  double worst_growth = -1.0;
  long method_only_total = 0;
  std::size_t n_points = 0;
  std::vector<std::pair<double, std::string>> series;
  try {
    // frames in chunks: read in parallel, cluster and analyse in order, write in parallel
    struct FrameInput {
      std::vector<Eigen::Vector3d> points;
      std::vector<Mat3> F;
      std::vector<double> volume;
      std::string path; // the last file read, for messages
    };
    auto read_frame = [&](std::size_t f) {
      FrameInput in;
      for (std::size_t src = 0; src < series_in.size(); ++src) {
        in.path = fs::path(pvds[src]).parent_path().string() + "/" + series_in[src][f].second;
        if (!fs::exists(in.path))
          throw InvalidInput(pvds[src] + " lists '" + series_in[src][f].second +
                             "', which is missing");
        const VtuFrame frame = read_vtu(in.path, {"F", "reference_volume"});
        if (!frame.fields.count("F")) continue; // particles that are not quadrature points
        const std::vector<double>& F9 = frame.field("F", 9);
        const std::size_t n = frame.points.size();
        in.F.reserve(in.F.size() + n), in.points.reserve(in.points.size() + n);
        for (std::size_t p = 0; p < n; ++p) {
          Mat3 x;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
              x(i, j) = F9[9 * p + 3 * i + j];
          in.F.push_back(x);
          in.points.push_back(frame.points[p]);
        }
        if (frame.fields.count("reference_volume")) {
          const auto& v = frame.field("reference_volume", 1);
          in.volume.insert(in.volume.end(), v.begin(), v.end());
        } else {
          in.volume.insert(in.volume.end(), n, 1.0); // an older run: points weigh the same
        }
      }
      return in;
    };
    const std::size_t chunk = 16;
    for (std::size_t c0 = 0; c0 < frames.size(); c0 += chunk) {
      const std::size_t nc = std::min(chunk, frames.size() - c0);
      auto t0 = Clock::now();
      std::vector<FrameInput> in(nc);
      parallel_for(int(nc), options.threads, [&](int i) { in[i] = read_frame(c0 + i); });
      t_read += seconds_since(t0);
      std::vector<FrameAudit> audited(nc);
      for (std::size_t i = 0; i < nc; ++i) {
        const std::size_t f = c0 + i;
        const double t = frames[f].first;
        const std::size_t n = in[i].points.size();
        if (f == 0) n_points = n;
        if (n != n_points)
          throw InvalidInput(in[i].path + ": frame " + std::to_string(f) + " has " +
                             std::to_string(n) + " quadrature points, frame 0 has " +
                             std::to_string(n_points) + " (frames of one run share their points)");
        if (n == 0) throw InvalidInput(in[i].path + ": no frame of the run carries F");
        try {
          audited[i] = audit_frame(*auditor, in[i].F, in[i].volume, long(f), t);
        } catch (const InvalidInput& e) {
          throw InvalidInput(in[i].path + ": " + e.what());
        }
        const FrameAudit& fa = audited[i];
        for (std::size_t p = 0; p < n; ++p) {
          const AuditedState& s = auditor->state(fa.cluster[p]);
          if (!(first_left.is_null() && !in_stable_domain(s.verdict)) &&
              !(first_method.is_null() && s.method_only_unstable()) &&
              !(s.growth_rate > worst_growth))
            continue;
          AuditSample here;
          here.time = t;
          here.frame = long(f);
          here.F = auditor->centre(fa.cluster[p]);
          here.state = s;
          const nlohmann::json w = where_json(here, long(p), in[i].points[p], out.dim, dt);
          if (first_left.is_null() && !in_stable_domain(s.verdict)) first_left = w;
          if (first_method.is_null() && s.method_only_unstable()) first_method = w;
          if (s.growth_rate > worst_growth) worst_growth = s.growth_rate, worst = w;
        }
        frame_rows.push_back(stats_json(fa.stats, fa.total_volume, long(f), t, long(n), dt));
        method_only_total += fa.stats.method_only_unstable;
        for (const AuditSample& a : fa.samples)
          out.samples.push_back(a);
        char name[64];
        std::snprintf(name, sizeof name, "audit_%06zu.vtu", f);
        series.emplace_back(t, name);
      }
      t0 = Clock::now();
      parallel_for(int(nc), options.threads, [&](int i) {
        const std::size_t n = in[i].points.size();
        // codes in one byte, derived rates in Float32 (7 digits): a picture's file, half the
        // bytes of Float64 throughout
        VtkField verdict{"verdict", 1, {}, VtkType::uint8},
            growth{"growth_rate_1_s", 1, {}, VtkType::float32},
            efold{"e_foldings_per_step", 1, {}, VtkType::float32},
            k{"critical_k_rad_m", 3, {}, VtkType::float32},
            material{"material_verdict", 1, {}, VtkType::uint8},
            method{"method_only", 1, {}, VtkType::uint8};
        for (VtkField* f : {&verdict, &growth, &efold, &material, &method})
          f->values.reserve(n);
        k.values.reserve(3 * n);
        for (std::size_t p = 0; p < n; ++p) {
          const AuditedState& s = auditor->state(audited[i].cluster[p]);
          verdict.values.push_back(verdict_code(s.verdict));
          growth.values.push_back(s.growth_rate);
          efold.values.push_back(s.growth_rate * dt);
          for (int a = 0; a < 3; ++a)
            k.values.push_back(s.k_critical(a));
          material.values.push_back(verdict_code(s.material));
          method.values.push_back(s.method_only_unstable() ? 1.0 : 0.0);
        }
        write_vtu((tmp / series[c0 + i].second).string(), in[i].points,
                  {verdict, growth, efold, k, material, method}, legend(), VtuEncoding{true, true});
      });
      t_write += seconds_since(t0);
      if (options.progress) options.progress(double(c0 + nc) / double(frames.size()));
    }
    const auto t0 = Clock::now();
    write_pvd((tmp / "audit.pvd").string(), series);
    write_file_atomically((tmp / "audit_states.csv").string(),
                          states_csv(out.samples, out.dim, dt));
    nlohmann::json& r = out.report;
    r["run"] = folder;
    r["run_status"] = summary.value("status", "unknown");
    r["scene"] = summary.at("scene");
    r["discretisation"] = discretisation_json(out.spec, out.material);
    r["dt_s"] = dt;
    r["frames"] = frame_rows;
    r["points_per_frame"] = n_points;
    r["first_left_stable_domain"] = first_left;
    r["first_method_only_instability"] = first_method;
    r["worst"] = worst;
    r["method_only_unstable_point_frames"] = method_only_total;
    r["clusters"] = {{"tolerance_on_F", options.tolerance},
                     {"max_deviation_from_centre", 0.5 * options.tolerance},
                     {"distinct_states", auditor->clusters()},
                     {"analysed", auditor->analysed()},
                     {"from_cache", auditor->from_cache()},
                     {"point_frames", long(n_points * frames.size())}};
    r["analysis"] = {
        {"k_samples_per_half_axis", options.stability.k_samples},
        {"refine", options.stability.refine},
        {"threads", options.threads},
        {"local_state", "infinite lattice of the run's arrangement at each point's F"}};
    r["legend"] = {{"verdict", "0 stable, 1 neutral, 2 unstable, 3 degenerate"},
                   {"method_only", "1: discretisation unstable where the material is stable"}};
    t_write += seconds_since(t0);
    t_cache0 = Clock::now();
    if (options.cache) auditor->save_cache((tmp / "audit_cache.bin").string()); // moved in below
    t_cache += seconds_since(t_cache0);
    const double run_wall =
        summary.contains("timing") ? summary["timing"].value("wall_s_this_session", 0.0) : 0.0;
    r["timing"] = {
        {"read_s", t_read},   {"analysis_s", auditor->seconds()},  {"write_s", t_write},
        {"cache_s", t_cache}, {"total_s", seconds_since(t_start)}, {"run_wall_s", run_wall}};
    write_file_atomically((tmp / "audit.json").string(), r.dump(2) + "\n");
    // all files are in place: move them in together, and drop frames of an earlier, longer audit
    for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
      const std::string nm = e.path().filename().string();
      if (nm.rfind("audit_", 0) == 0 && nm.size() > 4 &&
          nm.compare(nm.size() - 4, 4, ".vtu") == 0 && !fs::exists(tmp / nm))
        fs::remove(e.path());
    }
    for (const fs::directory_entry& e : fs::directory_iterator(tmp))
      fs::rename(e.path(), fs::path(folder) / e.path().filename());
    fs::remove_all(tmp);
  } catch (...) {
    fs::remove_all(tmp);
    throw;
  }
  return out;
}

// ---- preflight ----------------------------------------------------------------------------------

RunAudit preflight(Scene& scene, const AuditOptions& options) {
  options.validate();
  const AuditKeys keys = read_audit_keys(scene);
  const SceneStates st = scene_initial_states(scene);
  RunAudit out;
  out.dim = st.dim;
  out.spec = st.spec;
  out.material = st.material;
  auto auditor = detail::make_auditor(st.dim, st.spec, st.material, options);
  FrameAudit initial = audit_frame(*auditor, st.F, st.volume, -1, 0.0);
  for (AuditSample& a : initial.samples)
    out.samples.push_back(a);
  // the declared range: principal stretches in the lattice axes, or a list of F
  std::vector<Mat3> declared;
  if (!keys.lambda1.empty() || !keys.lambda2.empty() || !keys.lambda3.empty()) {
    const GridRange r1 =
        GridRange::parse(keys.lambda1.empty() ? "1:1:1" : keys.lambda1, "audit.lambda1");
    const GridRange r2 =
        GridRange::parse(keys.lambda2.empty() ? "1:1:1" : keys.lambda2, "audit.lambda2");
    const GridRange r3 =
        GridRange::parse(keys.lambda3.empty() ? "1:1:1" : keys.lambda3, "audit.lambda3");
    if (st.dim < 2 && r2.n * r3.n > 1)
      throw InvalidInput("audit.lambda2 / lambda3: a 1D scene has one stretch (audit.lambda1)");
    if (st.dim < 3 && r3.n > 1)
      throw InvalidInput("audit.lambda3 = '" + keys.lambda3 + "': a 2D scene is plane strain");
    if (double(r1.n) * r2.n * r3.n > 1e6)
      throw InvalidInput("audit.lambda1 x lambda2 x lambda3: " + num(double(r1.n) * r2.n * r3.n) +
                         " states, allowed up to 1e6");
    for (int c = 0; c < r3.n; ++c)
      for (int b = 0; b < r2.n; ++b)
        for (int a = 0; a < r1.n; ++a) {
          Mat3 F = Mat3::Identity();
          F(0, 0) = r1.value(a);
          if (st.dim > 1) F(1, 1) = r2.value(b);
          if (st.dim > 2) F(2, 2) = r3.value(c);
          declared.push_back(F);
        }
  }
  for (std::size_t i = 0; i < keys.states.size(); ++i) {
    const auto& row = keys.states[i];
    if (row.size() != std::size_t(st.dim * st.dim))
      throw InvalidInput("audit.states[" + std::to_string(i) + "] has " +
                         std::to_string(row.size()) + " entries, expected " +
                         std::to_string(st.dim * st.dim) + " (row-major F of a " +
                         std::to_string(st.dim) + "D scene)");
    Mat3 F = Mat3::Identity();
    for (int a = 0; a < st.dim; ++a)
      for (int b = 0; b < st.dim; ++b)
        F(a, b) = row[a * st.dim + b];
    declared.push_back(F);
  }
  FrameAudit range;
  if (!declared.empty()) {
    range = audit_frame(*auditor, declared, std::vector<double>(declared.size(), 1.0), -2, 0.0);
    for (AuditSample& a : range.samples)
      out.samples.push_back(a);
  }
  nlohmann::json& r = out.report;
  r["discretisation"] = discretisation_json(st.spec, st.material);
  r["initial"] = stats_json(initial.stats, initial.total_volume, -1, 0.0, long(st.F.size()), 0.0);
  if (!declared.empty())
    r["declared_range"] =
        stats_json(range.stats, range.total_volume, -2, 0.0, long(declared.size()), 0.0);
  r["clusters"] = {{"tolerance_on_F", options.tolerance},
                   {"distinct_states", auditor->clusters()},
                   {"analysed", auditor->analysed()}};
  r["timing"] = {{"analysis_s", auditor->seconds()}};
  return out;
}

// ---- the in-run audit ---------------------------------------------------------------------------

InRunAudit::InRunAudit(Scene& scene, const AuditOptions& options,
                       std::function<void(const std::string&)> log)
    : log_(std::move(log)) {
  const AuditKeys keys = read_audit_keys(scene);
  every_ = keys.every;
  if (every_ == 0) return;
  options.validate();
  const std::string kind = scene.text("scene.kind", "");
  const int dim = int(scene.integer("scene.dimension", kind == "bar" ? 1 : 2, 1, 3));
  dim_ = dim;
  auditor_ =
      detail::make_auditor(dim, read_discretisation(scene, dim), read_material(scene), options);
}

void InRunAudit::frame(long frame, double t, const std::vector<Mat3>& F,
                       const std::vector<double>& volume) {
  if (every_ == 0 || frame % every_ != 0) return;
  const auto t0 = Clock::now();
  const FrameAudit fa = audit_frame(*auditor_, F, volume, frame, t);
  seconds_ += seconds_since(t0);
  nlohmann::json row = stats_json(fa.stats, fa.total_volume, frame, t, long(F.size()), 0.0);
  row.erase("max_e_foldings_per_step");
  frames_.push_back(row);
  if (fa.stats.method_only_unstable > 0) ++method_only_frames_;
  if (first_.is_null() && fa.stats.method_only_unstable > 0) {
    for (std::size_t p = 0; p < F.size(); ++p) {
      const AuditedState& s = auditor_->state(fa.cluster[p]);
      if (!s.method_only_unstable()) continue;
      AuditSample here;
      here.time = t;
      here.frame = frame;
      here.F = auditor_->centre(fa.cluster[p]);
      here.state = s;
      first_ = where_json(here, long(p), Eigen::Vector3d::Zero(), dim_, 0.0);
      first_.erase("position_m");
      first_.erase("e_foldings_per_step");
      if (log_)
        log_("audit: first method-only instability at frame " + std::to_string(frame) +
             ", t = " + num(t) + " s, quadrature point " + std::to_string(p) + ": growth " +
             num(s.growth_rate) + " 1/s while the material is " + to_string(s.material) + " (" +
             std::to_string(fa.stats.method_only_unstable) + " of " + std::to_string(F.size()) +
             " points)");
      break;
    }
  }
}

void InRunAudit::finish(nlohmann::json& summary) const {
  if (every_ == 0) return;
  const double dt = summary.contains("time_step") ? summary["time_step"].value("dt_s", 0.0) : 0.0;
  nlohmann::json first = first_;
  if (!first.is_null()) first["e_foldings_per_step"] = first["growth_rate_1_s"].get<double>() * dt;
  summary["audit"] = {{"every_output_frame", every_},
                      {"frames_audited", frames_.size()},
                      {"frames_with_method_only_instability", method_only_frames_},
                      {"first_method_only_instability", first},
                      {"analysis_s", seconds_},
                      {"distinct_states", auditor_->clusters()},
                      {"frames", frames_}};
}

} // namespace mfstab
