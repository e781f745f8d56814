#pragma once
// Text from outside (scene names, file names) made safe for a one-line message.

#include <cstddef>
#include <string>
#include <string_view>

namespace a3 {

/// text with control characters and DEL escaped (\n, \t, \xHH) and backslashes doubled, cut
/// to at most maxBytes of the original (then "..." follows): never more than one line.
std::string printable(std::string_view text, std::size_t maxBytes = 80);

}  // namespace a3
