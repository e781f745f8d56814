#pragma once

#include <cstdint>
#include <string_view>

namespace a3 {

/// What a spring is for; the renderer colours by it, scenes set stiffness by it.
enum class SpringKind : std::uint8_t { kStructural, kShear, kFlex, kOther };

std::string_view toString(SpringKind kind);

}  // namespace a3
