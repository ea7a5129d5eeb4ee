// Points of the Taylor bar's surface and the approximation there: x^h(X) = sum_J phi_J x_J with the
// first-order (linearly complete) shape functions of the force's own kernel,
// phi_J = w_J + g~_J . (X - sum_K w_K X_K), the Shepard functions w_J and corrected gradients g~_J
// of the Lagrangian kernel at X (kernel.hpp): x^h reproduces every linear field,
// x^h(X) = F X + c for x_J = F X_J + c, and its gradient is the method's F (eq. 15). The kernel is
// not interpolating, so a particle is not a material point: the bar's radius is measured on x^h.
#pragma once

#include "mfstab/internal_force.hpp"

#include <vector>

namespace mfstab {

/// A reference point of the bar's surface and its first-order shape functions. Beside symmetry
/// planes the neighbours include mirror images (mirror_planes.hpp): entry k is then R_m x_J with
/// mask mirror[k].
struct SurfacePoint {
  Vec3 X;
  std::vector<int> particle;
  std::vector<double> phi;
  std::vector<unsigned char> mirror; // per entry, 0 = the particle itself
  /// x^h(X) = sum_k phi_k x_k for the particles' stacked positions x (m).
  Vec3 approximation(const Eigen::VectorXd& x, const MirrorPlanes<3>& planes) const;
};

/// Points of the side surface X = (R cos t, R sin t, z_min + Z), 0 <= Z <= 2 h in steps of h / 4,
/// t over the modelled angle (quarter: [0, pi/2], else [0, 2 pi)) in steps of about h / (4 R), with
/// their first-order shape functions phi_J = w_J - g~_J . sum_K w_K (X_K - X) from the force's own
/// kernel (Shepard functions w_J, corrected gradients g~_J, the same support).
std::vector<SurfacePoint> taylor_surface_points(const InternalForce<3>& force, double R,
                                                double z_min, double h, bool quarter);

/// The first-order shape functions of the force's kernel at the given reference points (as in
/// taylor_surface_points).
std::vector<SurfacePoint> first_order_points(const InternalForce<3>& force,
                                             const std::vector<Vec3>& points);

} // namespace mfstab
