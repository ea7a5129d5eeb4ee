#include "mfstab/leapfrog.hpp"

#include "mfstab/types.hpp"

#include <cmath>

namespace mfstab {

Leapfrog::Leapfrog(double dt) : dt_(dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InvalidInput("time step dt = " + num(dt) + " s: must be positive and finite");
}

void Leapfrog::start(SecondOrderSystem& system, LeapfrogState& s) const {
  system.constrain_velocity(s.t, s.v);
  s.a.resize(s.x.size());
  system.acceleration(s.t, s.x, s.a);
}

void Leapfrog::advance(SecondOrderSystem& system, LeapfrogState& s) const {
  const double half = 0.5 * dt_;
  s.v += half * s.a;
  system.constrain_velocity(s.t + half, s.v);
  s.x += dt_ * s.v;
  ++s.step;
  s.t = s.step * dt_; // no accumulated round-off in t
  system.acceleration(s.t, s.x, s.a);
  s.v += half * s.a;
  system.constrain_velocity(s.t, s.v);
}

void Leapfrog::advance(SecondOrderSystem& system, LeapfrogState& s, double dt) const {
  const double half = 0.5 * dt;
  s.v += half * s.a;
  system.constrain_velocity(s.t + half, s.v);
  s.x += dt * s.v;
  ++s.step;
  s.t += dt;
  system.acceleration(s.t, s.x, s.a);
  s.v += half * s.a;
  system.constrain_velocity(s.t, s.v);
}

} // namespace mfstab
