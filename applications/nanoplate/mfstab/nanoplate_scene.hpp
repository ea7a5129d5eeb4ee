// Scene kind nanoplate: the meshfree model of the paper's cracked nanoplate (section 4.2) with the
// Cauchy-Born material of the LJ triangular lattice (eq. 13-15, 19), loaded quasi-statically.
//
// The plate is the continuum of the atomic plate of atomic_plate.hpp (plate.atoms_x x atoms_y
// atoms of spacing a, reduced LJ units: lengths in sigma, energies in epsilon): the rectangle
// [0, W] x [0, H], W = (atoms_x - 1/2) a, H = (atoms_y - 1) sqrt(3)/2 a, which holds the same
// bonds per unit area as the lattice between its bottom and top rows. plate.particles per side
// (a regular (p-1) x (p-1) grid of cells, each split into two triangles, stress points by the
// finite-element mapping eq. 11-12; p = 20: 400 particles, 722 stress points), the Lagrangian
// kernel, and the crack of the atomic plate (length crack_fraction W, centred, on the line midway
// between the middle rows) by the visibility criterion. Bottom row held, top row displaced by
// (0, d) in `loading.steps` equal steps to d = strain H; each step starts, as the LAMMPS reference
// does, from the homogeneous stretch of the increment (y += Delta d y / (H + d_prev)) and is solved
// by Newton's method on the exact tangent (quasi_static.hpp).
//
// Example:
//   Scene s = Scene::from_file("solver/scenes/nanoplate.toml");
//   NanoplateSettings p = read_nanoplate_settings(s);
//   NanoplateModel m = build_nanoplate(p, 30);
//   NanoplateRun r = run_nanoplate(m, p, load_path(p));
// As a scene kind (mfstab run, mfstab modes --scene): nanoplate_kind.hpp.
#pragma once

#include "mfstab/atomic_plate.hpp"
#include "mfstab/internal_force.hpp"
#include "mfstab/quasi_static.hpp"
#include "mfstab/scene.hpp"

#include <nlohmann/json.hpp>

#include <optional>

namespace mfstab {

struct NanoplateSettings {
  CauchyBornTriangular material; // spacing a, epsilon, sigma, cutoff (reduced LJ units)
  KernelSettings kernel;         // Lagrangian only (the crack's rule)
  int atoms_x = 270, atoms_y = 322;
  double crack_fraction = 0.5;                  // crack length / W, [0, 1)
  CrackRule crack_rule = CrackRule::visibility; // particle_model.hpp
  double diffraction_exponent = 1.0;            // lambda of the diffraction rule, [1, 10]
  int particles = 20;                           // per side
  double strain = 0.02;                         // final nominal strain d / H
  int steps = 20;
  double newton_tolerance = 1e-10; // |f_int,f| / (mu a)
  int newton_iterations = 30;
  std::string output = "out/nanoplate";

  double width() const { return (atoms_x - 0.5) * material.spacing; }
  double height() const { return (atoms_y - 1) * 0.5 * std::sqrt(3.0) * material.spacing; }
  double crack_length() const { return crack_fraction * width(); }
  /// The atomic plate of the same size and crack (atomic_plate.hpp), its spacing the material's.
  AtomicPlate atomic_plate() const;
  /// Throws InvalidInput naming the value (spacing or LJ constants non-positive, a crack outside
  /// the plate, a load step that inverts the plate, too few particles).
  void validate() const;
};

/// Reads [material] (spacing, epsilon, sigma, cutoff), [discretisation] (kernel, weight, support,
/// gradient), [plate] and [loading] and validates them.
NanoplateSettings read_nanoplate_settings(const Scene& s);

/// The cumulative top displacements of the steps, strain H k / steps (sigma).
std::vector<double> load_path(const NanoplateSettings& p);

struct NanoplateModel {
  std::optional<InternalForce<2>> force;
  std::vector<char> fixed; // bottom row (both components) and top row (both)
  std::vector<int> bottom, top;
  double height = 0.0;
};

/// The meshfree plate of `particles` x `particles` particles. Throws InvalidInput when a particle
/// or stress point lies on the crack line (it would see both faces: choose an even count).
NanoplateModel build_nanoplate(const NanoplateSettings& p, int particles);

struct NanoplateStep {
  double top_displacement = 0.0; // sigma
  double energy = 0.0;           // stored energy sum_q V_q w_c(F_q), epsilon (per unit thickness
                                 // of one atomic layer: the lattice is 2D)
  NewtonResult newton;
  std::vector<Vec<2>> x;
};

struct NanoplateRun {
  int particles = 0, stress_points = 0;
  std::vector<NanoplateStep> steps; // steps[0]: unloaded
  double seconds = 0.0;             // building the model and all Newton solves
};

/// Loads the plate along `top_displacement` (cumulative, sigma). Throws DegenerateDiscretisation
/// if Newton cannot keep the model uninverted, InvalidInput for a non-finite displacement.
NanoplateRun run_nanoplate(const NanoplateModel& m, const NanoplateSettings& p,
                           const std::vector<double>& top_displacement);

/// The particle approximation at given reference points X_a (for instance the atoms): the
/// displacement of eq. 2, u(X_a) = sum_J w_J(X_a) u_J, and the Cauchy stress sigma = P F^T / J
/// with F(X_a) of eq. 15 (the Lagrangian kernel, visibility criterion included): the points are
/// quadrature points of zero volume in a copy of the model, so they add no force.
class ParticleProbe {
public:
  ParticleProbe(const InternalForce<2>& model, const std::vector<Vec<2>>& points);
  void evaluate(const Configuration<2>& c, std::vector<Vec<2>>& u,
                std::vector<Mat<2>>* cauchy = nullptr) const;

private:
  std::optional<InternalForce<2>> probe_;
};

/// Eq. 20-21 over points of equal weight: |u_ref - u| / |u_ref| (l2 norms of the point sets).
double relative_l2_error(const std::vector<Vec<2>>& reference, const std::vector<Vec<2>>& u);

} // namespace mfstab
