#include "kernel_output.hpp"

#include "mfstab/types.hpp"

#include <sstream>

namespace mfstab::cli {

namespace {

// "stable", "unstable" or "neutral" (W'' = 0 at the neighbour, or no neighbour in the support).
const char* verdict_word(const SweglePrediction& p) {
  if (p.curvature == 0.0) return "neutral";
  return p.destabilising ? "unstable" : "stable";
}

std::string verdict(const SweglePrediction& p) {
  if (p.curvature == 0.0) return "neutral (W'' = 0 there)";
  return std::string(verdict_word(p)) + (p.destabilising ? " (sigma W'' > 0)" : " (sigma W'' < 0)");
}

// W''(q) = d2W/dq2 at h = 1, q = r/h: C_d p''(u) / s^2, u = q / s.
double curvature_in_q(const KernelReport& r, double u) {
  const double s = r.convention.support_in_h;
  return r.normalisation_constant * weight_curvature(r.request.weight, u) / (s * s);
}

// The ranges of R0/dx where the neighbour (u = dx/R0) sits where W'' < 0: tension is stable there.
std::string tension_stable_ranges(const KernelReport& r) {
  std::vector<double> u{0.0};
  u.insert(u.end(), r.curvature_sign_changes.begin(), r.curvature_sign_changes.end());
  u.push_back(1.0);
  const double s = r.convention.support_in_h;
  std::string ranges;
  for (std::size_t i = 0; i + 1 < u.size(); ++i) {
    if (!(weight_curvature(r.request.weight, 0.5 * (u[i] + u[i + 1])) < 0.0)) continue;
    const std::string hi = u[i] == 0.0 ? "infinity" : fmt(1.0 / (u[i] * s));
    ranges += std::string(ranges.empty() ? "" : " and ") + "h/dx in (" + fmt(1.0 / (u[i + 1] * s)) +
              ", " + hi + ")";
  }
  return ranges.empty() ? "at no support (W'' >= 0 on the whole support)" : "for " + ranges;
}

// "1", "1 + 2.2e-16" or "1 - 2.2e-16".
std::string one_plus(double x) {
  const double d = x - 1.0;
  if (d == 0.0) return "1";
  return std::string(d > 0.0 ? "1 + " : "1 - ") + num(std::abs(d));
}

} // namespace

std::string kernel_report_text(const KernelReport& r) {
  const KernelConvention& c = r.convention;
  const int d = r.request.dim;
  const double s = c.support_in_h;
  std::ostringstream o;
  o << "kernel " << to_string(r.request.weight) << ", " << to_string(c.code)
    << " convention: " << c.name_in_code << " (" << c.source_file << "), " << d << "D\n"
    << "  W(r; h) = C_" << d << "/h^" << d << " p(r/" << (s == 1.0 ? "h" : "(" + fmt(s) + " h)")
    << "), C_" << d << " = " << fmt(r.normalisation_constant) << "; h: " << c.h_meaning << "\n"
    << "  h = " << fmt(r.h_over_dx) << " dx = " << fmt(r.h)
    << " m, support radius R0 = " << fmt(r.request.support_ratio)
    << " dx = " << fmt(r.support_radius) << " m (dx = " << fmt(r.request.spacing) << " m)\n";
  o << "normalisation: int W dV = " << one_plus(r.normalisation.value)
    << " (adaptive quadrature, GSL qag: error estimate " << num(r.normalisation.error_estimate)
    << ", " << r.normalisation.evaluations
    << " evaluations); fixed Gauss-Legendre rule: " << one_plus(r.fixed_rule_integral) << "\n";
  o << "Swegle (uncorrected SPH with a kernel in the current frame; a Lagrangian kernel is not "
       "subject to it):\n  W'' changes sign at ";
  if (r.curvature_sign_changes.empty()) o << "no r inside the support";
  for (std::size_t i = 0; i < r.curvature_sign_changes.size(); ++i)
    o << (i ? ", " : "") << "r/h = " << fmt(r.curvature_sign_changes[i] * s)
      << " (r/R0 = " << fmt(r.curvature_sign_changes[i]) << ")";
  o << "\n  neighbour at r = dx: r/h = " << fmt(r.tension.q * s);
  if (r.tension.q >= 1.0)
    o << ", outside the support (no neighbour interacts)\n";
  else
    o << ", d2W/dq2 = " << fmt(curvature_in_q(r, r.tension.q)) << " / h^" << d << "\n";
  o << "  tension: " << verdict(r.tension) << "; compression: " << verdict(r.compression) << "\n"
    << "  tension is stable at the neighbour " << tension_stable_ranges(r) << "\n";
  const TransformMinimum& f = r.fourier;
  o << "Fourier transform (Dehnen & Aly 2012; negative values allow the pairing instability):\n"
    << "  W^(0) = " << fmt(f.transform_at_zero) << "; "
    << (f.interior ? "lowest minimum" : "no local minimum; at the scan's end")
    << " W^(k) = " << num(f.value) << " (" << num(f.relative) << " W^(0)) at k h = " << fmt(f.k)
    << " (k dx = " << fmt(f.k / r.h_over_dx) << ", k R0 = " << fmt(f.k * s)
    << "; a lattice's k dx reaches pi along an axis)\n"
    << "  "
    << (f.negative() ? "negative: the transform allows the pairing instability"
                     : "non-negative over the scan")
    << " (scanned to k h = " << fmt(f.k_scanned) << ", |W^| < " << num(f.envelope_at_end)
    << " W^(0) over its last period)\n";
  return o.str();
}

nlohmann::json kernel_report_json(const KernelReport& r) {
  const KernelConvention& c = r.convention;
  const double s = c.support_in_h;
  nlohmann::json j;
  j["kernel"] = to_string(r.request.weight);
  j["convention"] = {{"code", to_string(c.code)},
                     {"name_in_code", c.name_in_code},
                     {"source_file", c.source_file},
                     {"h_meaning", c.h_meaning},
                     {"support_in_h", s},
                     {"constant", r.normalisation_constant}};
  j["dimension"] = r.request.dim;
  j["support_ratio"] = r.request.support_ratio;
  j["h_over_dx"] = r.h_over_dx;
  j["spacing_m"] = r.request.spacing;
  j["h_m"] = r.h;
  j["support_radius_m"] = r.support_radius;
  j["normalisation"] = {{"integral", r.normalisation.value},
                        {"error_estimate", r.normalisation.error_estimate},
                        {"evaluations", r.normalisation.evaluations},
                        {"fixed_rule_integral", r.fixed_rule_integral}};
  nlohmann::json changes = nlohmann::json::array();
  for (double u : r.curvature_sign_changes)
    changes.push_back({{"r_over_h", u * s}, {"r_over_support", u}});
  j["swegle"] = {{"curvature_sign_changes", changes},
                 {"neighbour_r_over_h", r.tension.q * s},
                 {"neighbour_r_over_support", r.tension.q},
                 {"curvature_at_neighbour_per_q2", curvature_in_q(r, r.tension.q)},
                 {"tension", verdict_word(r.tension)},
                 {"compression", verdict_word(r.compression)}};
  const TransformMinimum& f = r.fourier;
  j["fourier"] = {{"transform_at_zero", f.transform_at_zero},
                  {"minimum", f.value},
                  {"minimum_relative", f.relative},
                  {"negative", f.negative()},
                  {"local_minimum", f.interior},
                  {"k_h", f.k},
                  {"k_dx", f.k / r.h_over_dx},
                  {"k_support", f.k * s},
                  {"k_scanned_h", f.k_scanned},
                  {"envelope_at_end_relative", f.envelope_at_end},
                  {"transforms_evaluated", f.samples}};
  return j;
}

} // namespace mfstab::cli
