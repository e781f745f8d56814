#include "a3/viscous_drag.h"

namespace a3 {

void ViscousDrag::addForces(ConstPoints, ConstPoints v, double, Points f) const {
  // F_i = -k v_i
  f -= k_ * v;
}

}  // namespace a3
