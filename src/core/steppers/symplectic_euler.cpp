#include "steppers/symplectic_euler.h"

#include <stdexcept>
#include <string>

#include "a3/mechanical_system.h"

namespace a3 {

void SymplecticEuler::takeStep(ParticleSystem& system, double h) {
  if (!dynamic_cast<MechanicalSystem*>(&system))
    throw std::invalid_argument("solver v (" + std::string(name()) +
                                ") needs a mechanical "
                                "system (positions and velocities); system '" +
                                std::string(system.name()) + "' is not one");
  const State& X = system.state();
  const double t = system.time();
  fit(f_, X.size());
  fit(next_, X.size());
  // a(x_n, v_n, t_n) is the velocity block of f (pinned particles: their prescribed a).
  eval(system, X, t, f_);
  // v_{n+1} = v_n + h a,  x_{n+1} = x_n + h v_{n+1}
  velocities(next_) = velocities(X) + h * velocities(f_);
  positions(next_) = positions(X) + h * velocities(next_);
  stats_ = StepStats{};
  system.exchangeState(next_, t + h);
}

}  // namespace a3
