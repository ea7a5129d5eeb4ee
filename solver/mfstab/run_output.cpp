#include "mfstab/run_output.hpp"

#include "mfstab/io/vtk_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace mfstab {

template <int dim>
void write_vtk_frame(const std::string& dir, long frame, const LeapfrogState& s,
                     const ParticleSystem<dim>& sys, FrameSeries& particle_series,
                     FrameSeries& stress_series, bool binary) {
  const ParticleModel<dim>& m = sys.force().model();
  const Material& mat = sys.force().material();
  const HistoryMaterial* hm = sys.force().history_material();
  auto to3 = [](const auto& v) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int a = 0; a < dim; ++a)
      p(a) = v(a);
    return p;
  };
  const auto& Fq = sys.quadrature_F();
  const auto& Pq = sys.quadrature_P();
  // per-quadrature-point fields: F (3x3), det F, Cauchy stress (3x3), energy density, the
  // reference volume (m^dim), which the stability audit weighs the points by, and, with a history
  // material, the equivalent plastic strain and the plastic metric C^p^-1 (3x3, dimensionless):
  // the committed history h_n+1 at F_n+1, from which the audit analyses each point's own state
  auto qp_fields = [&](const std::vector<std::size_t>& qs) {
    VtkField F{"F", 9, {}}, J{"detF", 1, {}}, S{"cauchy_stress_Pa", 9, {}},
        W{"energy_density_J_m3", 1, {}}, V{"reference_volume", 1, {}},
        E{"equivalent_plastic_strain", 1, {}}, C{"plastic_metric_inverse", 9, {}};
    for (std::size_t q : qs) {
      V.values.push_back(m.quadrature[q].volume);
      const Mat3 F3 = embed_in_3d<dim, double>(Fq[q]);
      const double* h = hm ? sys.history().data() + q * hm->history_size() : nullptr;
      const Mat3 P3 =
          q < Pq.size() && dim == 3 ? embed_in_3d<dim, double>(Pq[q]) : first_piola(mat, F3);
      const Mat3 sigma = P3 * F3.transpose() / F3.determinant();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          F.values.push_back(F3(i, j)), S.values.push_back(sigma(i, j));
      J.values.push_back(F3.determinant());
      W.values.push_back(hm ? hm->elastic_energy(F3, h) : strain_energy(mat, F3));
      if (!hm) continue;
      E.values.push_back(hm->equivalent_plastic_strain(h));
      const Mat3 Cp = hm->plastic_metric_inverse(h);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          C.values.push_back(Cp(i, j));
    }
    std::vector<VtkField> out{F, J, S, W, V};
    if (hm) out.push_back(E), out.push_back(C);
    return out;
  };
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::size_t> particle_q(m.num_particles(), std::size_t(-1)), stress_q;
  for (std::size_t q = 0; q < m.quadrature.size(); ++q) {
    if (m.quadrature[q].is_stress_point())
      stress_q.push_back(q);
    else
      particle_q[m.quadrature[q].particle] = q;
  }
  VtkField u{"displacement_m", 3, {}}, v{"velocity_m_s", 3, {}}, id{"particle_id", 1, {}},
      vol{"lumped_volume", 1, {}}; // V^0_I (m^dim): m_I = rho0 V^0_I
  for (std::size_t I = 0; I < m.num_particles(); ++I) {
    id.values.push_back(static_cast<double>(I));
    vol.values.push_back(m.mass_volume[I]);
    const Vec<dim> x = s.x.template segment<dim>(I * dim);
    pts.push_back(to3(x));
    const Eigen::Vector3d d = to3(x - m.X[I]),
                          w = to3(Vec<dim>(s.v.template segment<dim>(I * dim)));
    for (int a = 0; a < 3; ++a)
      u.values.push_back(d(a)), v.values.push_back(w(a));
  }
  std::vector<VtkField> pf{u, v, id, vol};
  if (std::find(particle_q.begin(), particle_q.end(), std::size_t(-1)) == particle_q.end())
    for (auto& f : qp_fields(particle_q))
      pf.push_back(f);
  // the history material's constants as field data (the audit rebuilds the material from them)
  const std::vector<std::pair<std::string, double>> constants =
      hm ? hm->constants() : std::vector<std::pair<std::string, double>>{};
  char name[64];
  std::snprintf(name, sizeof name, "particles_%06ld.vtu", frame);
  write_vtu(dir + "/" + name, pts, pf, constants, VtuEncoding{binary});
  particle_series.emplace_back(s.t, name);
  write_pvd(dir + "/particles.pvd", particle_series);
  if (stress_q.empty()) return;
  std::vector<Eigen::Vector3d> sp;
  auto pos = [&](int J) -> Vec<dim> { return s.x.template segment<dim>(J * dim); };
  const Mat<dim> cell_now = (sys.cell_deformation() + s.t * sys.cell_rate()) * m.box.cell;
  for (std::size_t q : stress_q)
    sp.push_back(to3(sys.force().template quadrature_position<double>(q, pos, cell_now)));
  std::snprintf(name, sizeof name, "stress_points_%06ld.vtu", frame);
  std::vector<VtkField> sf = qp_fields(stress_q); // with reference_volume, V^S of eq. 8
  VtkField qid{"quadrature_point_id", 1, {}};
  for (std::size_t q : stress_q)
    qid.values.push_back(static_cast<double>(q));
  sf.push_back(qid);
  write_vtu(dir + "/" + name, sp, sf, constants, VtuEncoding{binary});
  stress_series.emplace_back(s.t, name);
  write_pvd(dir + "/stress_points.pvd", stress_series);
}

std::string join_series(const FrameSeries& s) {
  std::ostringstream o;
  o.precision(17);
  for (const auto& [t, f] : s)
    o << t << ' ' << f << '\n';
  return o.str();
}

FrameSeries split_series(const std::string& text) {
  FrameSeries s;
  std::istringstream in(text);
  double t;
  std::string f;
  while (in >> t >> f)
    s.emplace_back(t, f);
  return s;
}

template void write_vtk_frame<1>(const std::string&, long, const LeapfrogState&,
                                 const ParticleSystem<1>&, FrameSeries&, FrameSeries&, bool);
template void write_vtk_frame<2>(const std::string&, long, const LeapfrogState&,
                                 const ParticleSystem<2>&, FrameSeries&, FrameSeries&, bool);
template void write_vtk_frame<3>(const std::string&, long, const LeapfrogState&,
                                 const ParticleSystem<3>&, FrameSeries&, FrameSeries&, bool);

} // namespace mfstab
