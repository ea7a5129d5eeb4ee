// What a scene builder hands the run loop: the particle system with its boundary conditions, the
// observer of what the scene measures, the initial state, the time step and the end time.
#pragma once

#include "mfstab/leapfrog.hpp"
#include "mfstab/observers.hpp"
#include "mfstab/particle_system.hpp"

#include <memory>

namespace mfstab {

template <int dim>
struct SceneSetup {
  std::unique_ptr<ParticleSystem<dim>> system;
  std::unique_ptr<Observer<dim>> observer;
  LeapfrogState initial;
  double dt = 0.0, end_time = 0.0;
};

} // namespace mfstab
