#include "mfstab/chain_settings.hpp"

#include "mfstab/cauchy_born.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

namespace {
constexpr double pi = 3.14159265358979323846;
} // namespace

void ChainWave::evaluate(double X, double r0, double K, double m, double& u, double& v) const {
  u = v = 0.0;
  const double xi = X - centre * r0, s = width * r0, Lc = cut * r0;
  if (std::abs(xi) > Lc) return;
  const double ec = std::exp(-(Lc / s) * (Lc / s));
  const double g = std::exp(-(xi / s) * (xi / s));
  const double gc = (g - ec) / (1.0 - ec);
  const double dgc = -2.0 * xi / (s * s) * g / (1.0 - ec);
  const double w0 = std::sqrt(K / m);
  // a packet env(xi) cos(k xi) travelling right: v = env omega sin(k xi) - c_g env' cos(k xi)
  auto packet = [&](double env, double denv, double k, double& pu, double& pv) {
    pu = env * std::cos(k * xi);
    pv = right_going ? env * 2.0 * w0 * std::sin(0.5 * k * r0) * std::sin(k * xi) -
                           r0 * w0 * std::cos(0.5 * k * r0) * denv * std::cos(k * xi)
                     : 0.0;
  };
  if (wavenumber > 0.0) {
    packet(amplitude * gc, amplitude * dgc, wavenumber / r0, u, v);
    return;
  }
  double pu = 0.0, pv = 0.0;
  packet(amplitude * modulation * gc, amplitude * modulation * dgc, 2.0 * pi / (wavelength * r0),
         pu, pv);
  u = amplitude * gc + pu;
  v = (right_going ? -r0 * w0 * amplitude * dgc : 0.0) + pv;
}

Material chain_cauchy_born_material(const LennardJones& lj) {
  CauchyBornChain m;
  m.potential = lj;
  m.spacing = lj.equilibrium_distance();
  m.check();
  return m;
}

Material chain_small_strain_material(const LennardJones& lj) {
  const double r0 = lj.equilibrium_distance();
  const double modulus = lj.second_derivative(r0) * r0; // lambda + 2 mu
  return NeoHookean{modulus / 3.0, modulus / 3.0};
}

void ChainSettings::validate() const {
  potential.check();
  if (!(std::isfinite(atom_mass) && atom_mass > 0.0))
    throw InvalidInput("atom mass = " + num(atom_mass) + ": must be positive");
  if (full_atoms < 3 || full_atoms > 10000000)
    throw InvalidInput("full_atoms = " + std::to_string(full_atoms) + ": allowed 3 to 1e7");
  if (atoms < 3 || atoms > 10000000)
    throw InvalidInput("atoms = " + std::to_string(atoms) + ": allowed 3 to 1e7");
  if (particles < 2 || particles > 1000000)
    throw InvalidInput("particles = " + std::to_string(particles) + ": allowed 2 to 1e6");
  if (!(std::isfinite(spacing) && spacing >= 1.0 && spacing <= 1000.0))
    throw InvalidInput("continuum spacing h = " + num(spacing) +
                       " r0: allowed 1 to 1000 atom spacings");
  const double md_length = atoms - 1.0; // r0
  if (!(std::isfinite(overlap) && overlap >= 1.0))
    throw InvalidInput("bridging overlap = " + num(overlap) +
                       " h: must be at least one continuum spacing (1 h = " + num(spacing) +
                       " r0)");
  if (overlap * spacing > md_length)
    throw InvalidInput("bridging overlap = " + num(overlap) + " h = " + num(overlap * spacing) +
                       " r0: longer than the molecular domain (" + num(md_length) + " r0)");
  if (particles - 1.0 < overlap)
    throw InvalidInput("particles = " + std::to_string(particles) + " span " +
                       num(particles - 1.0) + " h: fewer than the overlap of " + num(overlap) +
                       " h, atoms there would not be covered by the continuum");
  const char* end[2] = {"left end X_B", "right end X_M"};
  for (int e = 0; e < 2; ++e) {
    for (double w : {md_weight[e], continuum_weight[e]})
      if (!(w >= 0.0 && w <= 1.0))
        throw InvalidInput("bridging weight " + num(w) + " at the overlap's " + end[e] +
                           ": allowed 0 to 1");
    const double sum = md_weight[e] + continuum_weight[e];
    if (std::abs(sum - 1.0) > 1e-12)
      throw InvalidInput("bridging weights md + continuum = " + num(md_weight[e]) + " + " +
                         num(continuum_weight[e]) + " = " + num(sum) + " at the overlap's " +
                         end[e] + ": must be 1 (a partition of unity)");
  }
  if (md_weight[0] != 1.0 || continuum_weight[1] != 1.0)
    throw InvalidInput("bridging md_weight = [" + num(md_weight[0]) + ", " + num(md_weight[1]) +
                       "], continuum_weight = [" + num(continuum_weight[0]) + ", " +
                       num(continuum_weight[1]) +
                       "]: the molecular weight must be 1 at X_B and the continuum weight 1 at "
                       "X_M (each model alone outside the overlap)");
  if (!(weight_floor > 0.0 && weight_floor < 1.0))
    throw InvalidInput("weight floor = " + num(weight_floor) + ": allowed (0, 1)");
  kernel.validate();
  if (band < 1 || band >= atoms - 1)
    throw InvalidInput("handshake band = " + std::to_string(band) + " bonds: allowed 1 to " +
                       std::to_string(atoms - 2));
  if (graded && !(grading > 1.0 && grading <= 4.0))
    throw InvalidInput("handshake grading ratio = " + num(grading) + ": allowed (1, 4]");
  if (!(std::isfinite(wave.amplitude) && wave.amplitude > 0.0 && wave.amplitude < 0.1))
    throw InvalidInput("wave amplitude = " + num(wave.amplitude) + " sigma: allowed (0, 0.1)");
  if (!(wave.width > 0.0 && wave.cut > 0.0 && wave.wavelength >= 2.0 && wave.wavenumber >= 0.0 &&
        wave.wavenumber <= pi))
    throw InvalidInput("wave width = " + num(wave.width) + ", cut = " + num(wave.cut) +
                       ", wavelength = " + num(wave.wavelength) +
                       ", k r0 = " + num(wave.wavenumber) +
                       ": width and cut must be positive, the wavelength at least 2 r0, k r0 in "
                       "[0, pi]");
  if (wave.centre - wave.cut < 0.0)
    throw InvalidInput("wave centre - cut = " + num(wave.centre - wave.cut) +
                       " r0: the wave must start inside the chain (>= 0)");
  if (kind != ChainModelKind::full_md) {
    const double start =
        kind == ChainModelKind::bridging ? md_length - overlap * spacing : md_length - band;
    if (wave.centre + wave.cut >= start)
      throw InvalidInput("wave centre + cut = " + num(wave.centre + wave.cut) +
                         " r0 reaches the coupling region starting at " + num(start) +
                         " r0: the initial wave must lie in the molecular domain");
  } else if (wave.centre + wave.cut > full_atoms - 1.0) {
    throw InvalidInput("wave centre + cut = " + num(wave.centre + wave.cut) +
                       " r0: beyond the chain's end at " + num(full_atoms - 1.0) + " r0");
  }
}

} // namespace mfstab
