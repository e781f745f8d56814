#pragma once
// A cheap check after each step that the simulation has not blown up.

#include <optional>
#include <string>

#include "a3/state.h"

namespace a3 {

/// States whose entries exceed this magnitude count as diverged (scenes are a few units wide).
inline constexpr double kDivergenceBound = 1e6;
/// A spring longer than this many times its rest length is torn: no sane run stretches one so
/// far (the default cloth's worst spring hangs at a few percent), and an explicit method that
/// has lost a cloth passes it within a step or two of the first wrong-looking frame.
inline constexpr double kTornStretch = 10.0;

/// Why X is not a sane state (a non-finite or huge entry), or nothing when it is fine.
std::optional<std::string> findDivergence(const State& X, double bound = kDivergenceBound);

}  // namespace a3
