#include "mfstab/audit_frames.hpp"

#include <algorithm>

namespace mfstab {

namespace detail {

namespace {

template <int dim>
class AuditorOf final : public AnyAuditor {
public:
  AuditorOf(const DiscretisationSpec& spec, const Material& m, const AuditOptions& o)
      : a_(spec, m, o) {}
  std::vector<int> audit(const std::vector<Mat3>& F, const std::vector<J2State>&) override {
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

template <int dim>
class J2AuditorOf final : public AnyAuditor {
public:
  J2AuditorOf(const DiscretisationSpec& spec, const J2Plasticity& j2, const AuditOptions& o)
      : a_(spec, j2, o) {}
  std::vector<int> audit(const std::vector<Mat3>& F, const std::vector<J2State>& h) override {
    return a_.audit(F, h);
  }
  std::vector<J2AuditedPoint> j2_points() const override {
    std::vector<J2AuditedPoint> p;
    for (int c = 0; c < a_.clusters(); ++c)
      p.push_back(a_.representative(c));
    return p;
  }
  std::optional<J2State> history(int c) const override { return a_.representative(c).history; }
  const AuditedState& state(int c) const override { return a_.state(c); }
  Mat3 centre(int c) const override { return a_.representative(c).F; }
  int clusters() const override { return a_.clusters(); }
  long analysed() const override { return a_.analysed(); }
  long from_cache() const override { return 0; }
  double seconds() const override { return a_.analysis_seconds(); }
  bool load_cache(const std::string&) override { return false; } // not cached (see its header)
  void save_cache(const std::string&) const override {}

private:
  J2StateAuditor<dim> a_;
};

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

const char* verdict_names[] = {"stable", "neutral", "unstable", "degenerate"};

} // namespace

std::shared_ptr<AnyAuditor> make_auditor(int dim, const DiscretisationSpec& spec, const Material& m,
                                         const AuditOptions& o,
                                         const std::optional<J2Plasticity>& j2) {
  if (j2 && dim == 2) return std::make_shared<J2AuditorOf<2>>(spec, *j2, o);
  if (j2 && dim == 3) return std::make_shared<J2AuditorOf<3>>(spec, *j2, o);
  if (j2)
    throw InvalidInput("scene.dimension = " + std::to_string(dim) +
                       ": the audit of J2 states takes 2D and 3D runs");
  if (dim == 1) return std::make_shared<AuditorOf<1>>(spec, m, o);
  if (dim == 2) return std::make_shared<AuditorOf<2>>(spec, m, o);
  if (dim == 3) return std::make_shared<AuditorOf<3>>(spec, m, o);
  throw InvalidInput("scene.dimension = " + std::to_string(dim) + ": allowed 1, 2, 3");
}

FrameAudit audit_frame(detail::AnyAuditor& auditor, const std::vector<Mat3>& F,
                       const std::vector<J2State>& history, const std::vector<double>& volume,
                       long frame, double t, double min_softness) {
  FrameAudit fa;
  fa.cluster = auditor.audit(F, history);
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
    fa.stats.soft_modes += s.soft_mode(min_softness);
    fa.stats.plastic_loading += s.plastic == 1;
    fa.stats.plastic_method_only += s.plastic == 1 && s.method_only_unstable();
    fa.stats.plastic_soft_modes += s.plastic == 1 && s.soft_mode(min_softness);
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
          {"soft_modes", st.soft_modes},
          {"plastic_loading", st.plastic_loading},
          {"plastic_method_only_unstable", st.plastic_method_only},
          {"plastic_soft_modes", st.plastic_soft_modes},
          {"max_growth_rate_1_s", st.max_growth},
          {"max_e_foldings_per_step", st.max_growth * dt}};
}

nlohmann::json where_json(const AuditSample& s, long point, const Eigen::Vector3d& x, int dim,
                          double dt) {
  nlohmann::json w = {{"frame", s.frame},
                      {"time_s", s.time},
                      {"point", point},
                      {"position_m", vector_json(x, dim)},
                      {"F", matrix_json(s.F, dim)},
                      {"verdict", to_string(s.state.verdict)},
                      {"material_verdict", to_string(s.state.material)},
                      {"growth_rate_1_s", s.state.growth_rate},
                      {"min_normalised", s.state.min_normalised},
                      {"material_min_normalised", s.state.material_min_normalised},
                      {"plastic_loading", s.state.plastic == 1},
                      {"e_foldings_per_step", s.state.growth_rate * dt},
                      {"critical_k_rad_m", vector_json(s.state.k_critical, dim)}};
  if (s.history) { // the state analysed, whole (3D): `mfstab point --material j2` repeats it
    w["F"] = matrix_json(s.F, 3);
    w["plastic_metric_inverse"] = matrix_json(s.history->plastic_metric_inverse, 3);
    w["equivalent_plastic_strain"] = s.history->eps_p;
  }
  return w;
}

} // namespace detail

} // namespace mfstab
