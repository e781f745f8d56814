#include "a3/stepper_registry.h"

#include "steppers/forward_euler.h"
#include "steppers/implicit_euler.h"
#include "steppers/rk4.h"
#include "steppers/rk45.h"
#include "steppers/small_steps.h"
#include "steppers/symplectic_euler.h"
#include "steppers/trapezoidal.h"

namespace a3 {

namespace {
template <class S>
std::unique_ptr<TimeStepper> make() {
  return std::make_unique<S>();
}
}  // namespace

const std::vector<StepperInfo>& steppers() {
  static const std::vector<StepperInfo> table = {
      {'e', "Euler", "forward (explicit) Euler, order 1", 1e-4, make<ForwardEuler>, false, true},
      {'t', "Trapezoidal", "explicit trapezoidal rule (Heun), order 2", 0.002, make<Trapezoidal>,
       false, true},
      {'r', "RK4", "classic Runge-Kutta, order 4", 0.01, make<RK4>, false, true},
      {'i', "ImplicitEuler", "linearized backward Euler, order 1", 1.0 / 30, make<ImplicitEuler>,
       true, false},
      {'a', "RK45", "adaptive Dormand-Prince 5(4), --tol", 0.01, make<RK45>, false, true},
      {'v', "SymplecticEuler", "semi-implicit Euler, order 1", 0.002, make<SymplecticEuler>, true,
       true},
      {'x', "XPBD", "position-based small steps, --substeps, --iterations", 1.0 / 60,
       make<SmallSteps>, true, true},
  };
  return table;
}

const StepperInfo* findStepper(char letter) {
  for (const StepperInfo& s : steppers())
    if (s.letter == letter) return &s;
  return nullptr;
}

std::string stepperLetters() {
  std::string out;
  for (const StepperInfo& s : steppers()) {
    if (!out.empty()) out += ", ";
    out += s.letter;
    out += " (";
    out += s.name;
    out += ")";
  }
  return out;
}

}  // namespace a3
