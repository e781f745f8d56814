#include "constraints/drift_control.h"

#include "constraints/rigid_constraints.h"
#include "constraints/rigid_projection.h"

namespace a3 {

void controlDrift(MechanicalSystem& system, const DriftControl& drift) {
  system.rigidConstraints().setFeedback(drift.stiffness, drift.damping);
  if (drift.project && !system.rigidConstraints().empty() &&
      !system.findProjection<RigidProjection>())
    system.addProjection(std::make_unique<RigidProjection>(system));
}

}  // namespace a3
