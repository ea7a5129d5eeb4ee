#include "mfstab/audit_report.hpp"

#include "mfstab/io/vtk_writer.hpp"
#include "mfstab/scene_settings.hpp"

#include <Eigen/Eigenvalues>

#include <charconv>

namespace mfstab {

namespace fs = std::filesystem;

namespace {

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

std::vector<std::pair<std::string, double>> legend() {
  return {{"verdict_0_stable", 0},
          {"verdict_1_neutral", 1},
          {"verdict_2_unstable", 2},
          {"verdict_3_degenerate", 3},
          {"method_only_1_unstable_discretisation_stable_material", 1}};
}

} // namespace

void write_audit_vtu(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                     const detail::AnyAuditor& auditor, const std::vector<int>& cluster,
                     double dt) {
  const std::size_t n = points.size();
  // codes in one byte, derived rates in Float32 (7 digits): a picture's file, half the bytes of
  // Float64 throughout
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
    const AuditedState& s = auditor.state(cluster[p]);
    verdict.values.push_back(verdict_code(s.verdict));
    growth.values.push_back(s.growth_rate);
    efold.values.push_back(s.growth_rate * dt);
    for (int a = 0; a < 3; ++a)
      k.values.push_back(s.k_critical(a));
    material.values.push_back(verdict_code(s.material));
    method.values.push_back(s.method_only_unstable() ? 1.0 : 0.0);
  }
  write_vtu(path, points, {verdict, growth, efold, k, material, method}, legend(),
            VtuEncoding{true, true});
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

PartialFolder::PartialFolder(const std::string& folder)
    : folder_(folder), tmp_(fs::path(folder) / ".audit-partial") {
  fs::remove_all(tmp_);
  fs::create_directories(tmp_);
}

PartialFolder::~PartialFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(tmp_, ec);
}

void PartialFolder::commit() {
  // all files are in place: move them in together, and drop frames of an earlier, longer audit
  for (const fs::directory_entry& e : fs::directory_iterator(folder_)) {
    const std::string nm = e.path().filename().string();
    if (nm.rfind("audit_", 0) == 0 && nm.size() > 4 && nm.compare(nm.size() - 4, 4, ".vtu") == 0 &&
        !fs::exists(tmp_ / nm))
      fs::remove(e.path());
  }
  for (const fs::directory_entry& e : fs::directory_iterator(tmp_))
    fs::rename(e.path(), folder_ / e.path().filename());
  fs::remove_all(tmp_);
  committed_ = true;
}

} // namespace mfstab
