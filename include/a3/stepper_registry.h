#pragma once
// Solver letter → stepper. Adding a stepper is one file and one line in stepper_registry.cpp.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "a3/time_stepper.h"

namespace a3 {

struct StepperInfo {
  char letter;
  std::string_view name;
  std::string_view description;
  double defaultStep;  ///< a step size at which it is stable on the default cloth
  std::unique_ptr<TimeStepper> (*make)();
  bool mechanicalOnly;  ///< steps only a MechanicalSystem (its takeStep throws on others)
  /// steps systems with rigid constraints (constraints/rigid_constraints.h); implicit Euler does
  /// not (its takeStep throws on them)
  bool rigidConstraints;
};

/// Every registered stepper, in the order of the help text.
const std::vector<StepperInfo>& steppers();
/// The stepper of this letter, or nullptr.
const StepperInfo* findStepper(char letter);
/// "e (Euler), t (Trapezoidal), r (RK4)": for error messages.
std::string stepperLetters();

}  // namespace a3
