#include "mfstab/nanoplate_scene.hpp"

#include "mfstab/arrangement.hpp"
#include "mfstab/input_checks.hpp"
#include "mfstab/scene_settings.hpp"
#include "mfstab/timing.hpp"

namespace mfstab {

AtomicPlate NanoplateSettings::atomic_plate() const {
  return make_atomic_plate(atoms_x, atoms_y, material.spacing, crack_length());
}

void NanoplateSettings::validate() const {
  material.check(); // spacing, epsilon, sigma > 0, cutoff > r0
  kernel.validate();
  if (kernel.frame != KernelFrame::lagrangian)
    throw InvalidInput(
        "discretisation.kernel = '" + to_string(kernel.frame) +
        "': the nanoplate's crack (visibility or diffraction rule) needs the lagrangian kernel");
  if (!(diffraction_exponent >= 1.0 && diffraction_exponent <= 10.0))
    throw InvalidInput("plate.diffraction_exponent = " + num(diffraction_exponent) +
                       ": allowed [1, 10]");
  if (atoms_x < 4 || atoms_y < 4 || atoms_x > 100000 || atoms_y > 100000)
    throw InvalidInput("plate.atoms_x x atoms_y = " + std::to_string(atoms_x) + " x " +
                       std::to_string(atoms_y) + ": allowed 4 to 100000 each");
  if (!(std::isfinite(crack_fraction) && crack_fraction >= 0.0 && crack_fraction < 1.0))
    throw InvalidInput("plate.crack_fraction = " + num(crack_fraction) +
                       ": the crack must lie inside the plate, allowed [0, 1)");
  if (particles < 4 || particles > 2000)
    throw InvalidInput("plate.particles = " + std::to_string(particles) +
                       " per side: allowed 4 to 2000");
  if (steps < 1 || steps > 10000)
    throw InvalidInput("loading.steps = " + std::to_string(steps) + ": allowed 1 to 10000");
  if (!std::isfinite(strain) || std::abs(strain) > 1.0)
    throw InvalidInput("loading.strain = " + num(strain) + ": allowed [-1, 1]");
  // the first step's homogeneous stretch 1 + strain / steps is the smallest: it must stay > 0
  const double stretch = 1.0 + strain / steps;
  if (!(stretch > 0.0))
    throw InvalidInput("loading.strain / loading.steps = " + num(strain / steps) +
                       ": the step's stretch 1 + " + num(strain / steps) +
                       " inverts the elements (det F <= 0)");
  if (!(newton_tolerance > 0.0 && newton_tolerance < 1.0))
    throw InvalidInput("loading.newton_tolerance = " + num(newton_tolerance) + ": allowed (0, 1)");
  if (newton_iterations < 1 || newton_iterations > 1000)
    throw InvalidInput("loading.newton_iterations = " + std::to_string(newton_iterations) +
                       ": allowed 1 to 1000");
  (void)atomic_plate(); // the crack inside the atomic plate
}

NanoplateSettings read_nanoplate_settings(const Scene& s) {
  NanoplateSettings p;
  const std::string name = s.text("material.name", "cauchy-born-lj");
  if (name != "cauchy-born-lj")
    throw InvalidInput("material.name = '" + name + "': the nanoplate takes cauchy-born-lj");
  const double big = 1e12;
  LennardJones& lj = p.material.potential;
  lj.epsilon = s.number("material.epsilon", 1.0, -big, big);
  lj.sigma = s.number("material.sigma", 1.0, -big, big);
  p.material.spacing = s.number("material.spacing", lj.equilibrium_distance(), -big, big);
  lj.cutoff = s.number("material.cutoff", 1.5 * lj.equilibrium_distance(), -big, big);
  if (!(p.material.spacing > 0.0))
    throw InvalidInput("material.spacing = " + num(p.material.spacing) +
                       " sigma: the lattice spacing must be > 0");
  if (!(lj.epsilon > 0.0))
    throw InvalidInput("material.epsilon = " + num(lj.epsilon) + ": must be > 0");
  if (!(lj.sigma > 0.0)) throw InvalidInput("material.sigma = " + num(lj.sigma) + ": must be > 0");
  if (!(lj.cutoff > 0.0))
    throw InvalidInput("material.cutoff = " + num(lj.cutoff) + " sigma: must be > 0");
  p.material.update();
  const DiscretisationSpec d = read_discretisation(s, 2);
  if (d.arrangement != Arrangement::triangles || d.integration != Integration::stress_points)
    throw InvalidInput("the nanoplate is built of triangles with stress points: "
                       "discretisation.arrangement = 'triangles', integration = 'stress-points'");
  p.kernel = d.kernel;
  p.atoms_x = int(s.integer("plate.atoms_x", 270, -100000000, 100000000));
  p.atoms_y = int(s.integer("plate.atoms_y", 322, -100000000, 100000000));
  p.crack_fraction = s.number("plate.crack_fraction", 0.5, -big, big);
  p.crack_rule = scene_choice(s, "plate.crack_rule", CrackRule::visibility);
  p.diffraction_exponent = s.number("plate.diffraction_exponent", 1.0, -big, big);
  p.particles = int(s.integer("plate.particles", 20, -100000000, 100000000));
  p.strain = s.number("loading.strain", 0.02, -big, big);
  p.steps = int(s.integer("loading.steps", 20, -100000000, 100000000));
  p.newton_tolerance = s.number("loading.newton_tolerance", 1e-10, -big, big);
  p.newton_iterations = int(s.integer("loading.newton_iterations", 30, -100000000, 100000000));
  p.output = s.text("run.output", "out/nanoplate");
  p.validate();
  require_memory(double(p.particles) * p.particles * bytes_per_particle(2) * 4.0,
                 "plate.particles = " + std::to_string(p.particles));
  return p;
}

std::vector<double> load_path(const NanoplateSettings& p) {
  std::vector<double> d;
  for (int k = 1; k <= p.steps; ++k)
    d.push_back(p.strain * p.height() * k / p.steps);
  return d;
}

NanoplateModel build_nanoplate(const NanoplateSettings& p, int particles) {
  NanoplateSettings q = p;
  q.particles = particles;
  q.validate();
  const double W = p.width(), H = p.height();
  const int cells = particles - 1;
  SimplexMesh<2> mesh = make_triangulated_lattice_mesh(cells, cells, 1.0, false);
  for (Vec<2>& x : mesh.nodes)
    x = Vec<2>(x(0) * W / cells, x(1) * H / cells);
  const double h = std::max(W, H) / cells;
  ParticleModel<2> model = model_from_mesh(mesh, Integration::stress_points, h);
  const double L = p.crack_length(), yc = p.atomic_plate().crack_y();
  if (L > 0.0) {
    model.cracks.push_back({Vec<2>(0.5 * (W - L), yc), Vec<2>(0.5 * (W + L), yc)});
    model.crack_rule = p.crack_rule;
    model.diffraction_exponent = p.diffraction_exponent;
    for (const QuadraturePoint<2>& qp : model.quadrature)
      if (std::abs(qp.X(1) - yc) < 1e-9 * h && std::abs(qp.X(0) - 0.5 * W) <= 0.5 * L)
        throw InvalidInput("plate.particles = " + std::to_string(particles) + ": a " +
                           (qp.is_stress_point() ? "stress point" : "particle") +
                           " lies on the crack line y = " + num(yc) +
                           " sigma and would see both faces; choose an even number");
  }
  NanoplateModel m;
  m.height = H;
  m.fixed.assign(model.X.size() * 2, 0);
  for (std::size_t I = 0; I < model.X.size(); ++I) {
    const double y = model.X[I](1);
    if (y < 1e-9 * h) m.bottom.push_back(int(I));
    if (y > H - 1e-9 * h) m.top.push_back(int(I));
  }
  for (int I : m.bottom)
    m.fixed[2 * I] = m.fixed[2 * I + 1] = 1;
  for (int I : m.top)
    m.fixed[2 * I] = m.fixed[2 * I + 1] = 1;
  m.force.emplace(std::move(model), p.kernel, Material(p.material));
  return m;
}

NanoplateRun run_nanoplate(const NanoplateModel& m, const NanoplateSettings& p,
                           const std::vector<double>& top_displacement) {
  const auto t0 = Clock::now();
  const InternalForce<2>& force = *m.force;
  const ParticleModel<2>& model = force.model();
  NanoplateRun run;
  run.particles = int(model.num_particles());
  for (const QuadraturePoint<2>& qp : model.quadrature)
    run.stress_points += qp.is_stress_point() ? 1 : 0;
  NewtonOptions opt;
  opt.tolerance = p.newton_tolerance;
  opt.max_iterations = p.newton_iterations;
  opt.force_scale = p.material.shear_modulus() * p.material.spacing; // epsilon/sigma
  Configuration<2> c;
  c.x = model.X;
  NanoplateStep s0;
  s0.x = c.x;
  s0.energy = stored_energy<2>(force, c);
  run.steps.push_back(s0);
  NewtonSolver<2> solver(force, m.fixed, opt);
  double previous = 0.0;
  for (std::size_t k = 0; k < top_displacement.size(); ++k) {
    const double d = top_displacement[k];
    if (!std::isfinite(d))
      throw InvalidInput("top displacement " + num(d) + ": must be a finite number");
    // the increment as a homogeneous stretch between the bottom (y = 0) and the top row
    const double span = m.height + previous;
    if (!(1.0 + (d - previous) / span > 0.0))
      throw InvalidInput("load step " + std::to_string(k + 1) + ": displacement increment " +
                         num(d - previous) + " sigma inverts the plate (det F <= 0)");
    for (Vec<2>& x : c.x)
      x(1) += (d - previous) * x(1) / span;
    for (int I : m.bottom)
      c.x[I] = model.X[I];
    for (int I : m.top)
      c.x[I] = model.X[I] + Vec<2>(0.0, d);
    NanoplateStep st;
    st.top_displacement = d;
    try {
      st.newton = solver.solve(c);
    } catch (const DegenerateDiscretisation& e) {
      throw DegenerateDiscretisation("load step " + std::to_string(k + 1) + " (top displacement " +
                                     num(d) + " sigma): " + e.what());
    }
    st.energy = stored_energy<2>(force, c);
    st.x = c.x;
    run.steps.push_back(std::move(st));
    previous = d;
  }
  run.seconds = seconds_since(t0);
  return run;
}

ParticleProbe::ParticleProbe(const InternalForce<2>& model, const std::vector<Vec<2>>& points) {
  ParticleModel<2> m = model.model();
  m.quadrature.clear();
  for (const Vec<2>& X : points)
    m.quadrature.push_back({X, 0.0, -1}); // zero volume: no force, only the fields
  KernelSettings fields = model.settings();
  fields.stabilisation = 0.0; // it adds forces only, and the zero volumes would carry none
  probe_.emplace(std::move(m), fields, model.material());
}

void ParticleProbe::evaluate(const Configuration<2>& c, std::vector<Vec<2>>& u,
                             std::vector<Mat<2>>* cauchy) const {
  const InternalForce<2>& f = *probe_;
  const ParticleModel<2>& m = f.model();
  auto pos = [&](int J) -> const Vec<2>& { return c.x[J]; };
  const Mat<2> cell = c.cell_deformation * m.box.cell;
  const std::size_t n = m.quadrature.size();
  u.resize(n);
  if (cauchy) cauchy->resize(n);
  QuadratureContribution<2, double> qc;
  for (std::size_t q = 0; q < n; ++q) {
    u[q] = f.quadrature_position<double>(q, pos, cell) - m.quadrature[q].X; // eq. 2
    if (!cauchy) continue;
    f.contribution<double>(q, pos, c, nullptr, qc);
    (*cauchy)[q] = qc.P * qc.F.transpose() / qc.F.determinant(); // sigma = P F^T / J
  }
}

double relative_l2_error(const std::vector<Vec<2>>& reference, const std::vector<Vec<2>>& u) {
  if (reference.size() != u.size())
    throw InvalidInput("l2 error of " + std::to_string(u.size()) + " points against " +
                       std::to_string(reference.size()));
  double e = 0.0, r = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i)
    e += (reference[i] - u[i]).squaredNorm(), r += reference[i].squaredNorm();
  return r > 0.0 ? std::sqrt(e / r) : std::sqrt(e);
}

} // namespace mfstab
