// The rate-form SPH patch (src/mfstab/ulsph_patch.hpp) as a FirstOrderSystem: rate() is
// ulsph_rates, the viscosity switched as the settings say; after_stage() wraps the positions into
// the periodic cell (PySPH's update_domain); the velocities are the kicked unknowns.
#pragma once

#include "mfstab/first_order_system.hpp"
#include "mfstab/ulsph_patch.hpp"

namespace mfstab {

template <int dim>
class UlsphSystem : public FirstOrderSystem {
public:
  UlsphSystem(const UlsphSettings& settings, UlsphPatch<dim> patch);
  int size() const override { return patch_.particles() * UlsphLayout<dim>::unknowns; }
  void rate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) override;
  void after_stage(Eigen::VectorXd& y) override { wrap_positions<dim>(patch_, y); }
  std::vector<bool> kicked() const override;
  const UlsphModel<dim>& model() const { return model_; }
  const UlsphPatch<dim>& patch() const { return patch_; }
  long evaluations() const { return evaluations_; }

private:
  UlsphModel<dim> model_;
  UlsphPatch<dim> patch_;
  long evaluations_ = 0;
};

} // namespace mfstab
