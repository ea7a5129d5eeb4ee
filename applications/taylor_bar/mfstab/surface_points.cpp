#include "mfstab/surface_points.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

std::vector<SurfacePoint> first_order_points(const InternalForce<3>& force,
                                             const std::vector<Vec3>& points) {
  const ParticleModel<3>& m = force.model();
  const NeighbourSearch<3> search(m.X, m.box, force.support_radius());
  std::vector<SurfacePoint> out;
  for (const Vec3& X : points) {
    SurfacePoint p;
    p.X = X;
    std::vector<Vec3> offsets;
    m.mirrors.for_each_neighbour(
        search, p.X, m.X, force.plane_tolerance(),
        [&](int j, const Vec3& d, const Eigen::Matrix<int, 3, 1>&, unsigned mask) {
          p.particle.push_back(j);
          p.mirror.push_back(static_cast<unsigned char>(mask));
          offsets.push_back(d);
        });
    const KernelAtPoint<3, double> k = evaluate_kernel<3, double>(
        offsets, force.settings().weight, force.support_radius(), GradientKind::corrected);
    Vec3 centre = Vec3::Zero(); // sum_K w_K X_K - X
    for (std::size_t j = 0; j < offsets.size(); ++j)
      centre += k.w[j] * offsets[j];
    for (std::size_t j = 0; j < offsets.size(); ++j)
      p.phi.push_back(k.w[j] - k.grad[j].dot(centre));
    out.push_back(std::move(p));
  }
  return out;
}

Vec3 SurfacePoint::approximation(const Eigen::VectorXd& x, const MirrorPlanes<3>& planes) const {
  Vec3 xh = Vec3::Zero();
  for (std::size_t k = 0; k < particle.size(); ++k) {
    const Vec3 xk = x.segment<3>(3 * particle[k]);
    xh += phi[k] * (mirror[k] != 0 ? planes.reflect_point(xk, mirror[k]) : xk);
  }
  return xh;
}

std::vector<SurfacePoint> taylor_surface_points(const InternalForce<3>& force, double R,
                                                double z_min, double h, bool quarter) {
  const double angle = quarter ? 0.5 * M_PI : 2.0 * M_PI;
  const int n_t = std::max(4, int(std::ceil(angle * R / (0.25 * h))));
  std::vector<Vec3> points;
  for (int iz = 0; iz <= 8; ++iz)
    for (int it = 0; it <= n_t - (quarter ? 0 : 1); ++it) {
      const double t = angle * it / n_t;
      points.emplace_back(R * std::cos(t), R * std::sin(t),
                          iz == 0 ? z_min : z_min + 0.25 * h * iz);
    }
  return first_order_points(force, points);
}

} // namespace mfstab
