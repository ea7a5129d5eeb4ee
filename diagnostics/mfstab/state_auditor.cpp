#include "mfstab/state_auditor.hpp"

#include "mfstab/stability_map.hpp"
#include "mfstab/timing.hpp"

#include <cmath>
#include <cstdio>

namespace mfstab {

void AuditOptions::validate() const {
  if (!(std::isfinite(tolerance) && tolerance >= 1e-8 && tolerance <= 0.1))
    throw InvalidInput("audit tolerance = " + num(tolerance) +
                       ": allowed 1e-8 to 0.1 (on the entries of F)");
  if (threads < 0)
    throw InvalidInput("audit threads = " + std::to_string(threads) + ": must be >= 0");
  if (!(min_softness >= 0.0 && min_softness <= 1.0))
    throw InvalidInput("audit min_softness = " + num(min_softness) +
                       ": allowed 0 to 1 (a fraction of the material's softest wave)");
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

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

} // namespace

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
  const StateResult<dim> m = exact_state<dim>(material_, density_, F);
  s.material = m.verdict;
  s.material_min_normalised = m.min_normalised; // min_N Q / mu0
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

template class StateAuditor<1>;
template class StateAuditor<2>;
template class StateAuditor<3>;

} // namespace mfstab
