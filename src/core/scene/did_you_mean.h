#pragma once
// The name a user most likely meant, for messages about a misspelt one ("clth" for "cloth").

#include <string>
#include <string_view>
#include <vector>

namespace a3 {

/// " (did you mean 'cloth'?)" when exactly one of `names` is nearest to `given` within a
/// small edit distance (insertions, deletions, substitutions and swaps of neighbours, case
/// ignored: none for names of one or two letters, at most 1 up to 4 letters, 2 for longer
/// ones), else "".
std::string didYouMean(std::string_view given, const std::vector<std::string_view>& names);

}  // namespace a3
