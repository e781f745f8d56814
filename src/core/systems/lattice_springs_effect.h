#pragma once
// The "springs" effect of a lattice system (cloth, jelly) as scene files spell it.

#include "a3/system_type.h"

namespace a3 {

/// Structural, shear and flex stiffness, the rest-length scale and the dampers (c = damping ×
/// k) of P (ClothParams, JellyParams); listed without a field, it takes P's default.
template <class P>
SystemEffect latticeSpringsEffect(P& p) {
  return {"springs", p.kStructural != 0 || p.kShear != 0 || p.kFlex != 0,
          [&p] { p.kStructural = p.kShear = p.kFlex = p.damping = 0; },
          [&p](SceneFields& f) {
            if (f.reading()) {
              const P d;
              p.kStructural = d.kStructural;
              p.kShear = d.kShear;
              p.kFlex = d.kFlex;
              p.restLengthScale = d.restLengthScale;
              p.damping = d.damping;
            }
            f.nonNegative("structural", p.kStructural);
            f.nonNegative("shear", p.kShear);
            f.nonNegative("flex", p.kFlex);
            f.positive("restScale", p.restLengthScale);
            f.nonNegative("damping", p.damping);
          }};
}

}  // namespace a3
