#include "scene/did_you_mean.h"

#include <algorithm>
#include <cctype>
#include <climits>

#include "scene/printable.h"

namespace a3 {

namespace {

/// The optimal string alignment distance (Damerau-Levenshtein without moving a letter twice):
/// d(i, j) = min(d(i-1, j) + 1, d(i, j-1) + 1, d(i-1, j-1) + [a_i != b_j],
///               d(i-2, j-2) + 1 if a_i a_{i-1} = b_{j-1} b_j swapped).
int editDistance(std::string_view a, std::string_view b) {
  auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) ==
           std::tolower(static_cast<unsigned char>(y));
  };
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

}  // namespace

std::string didYouMean(std::string_view given, const std::vector<std::string_view>& names) {
  // Long input is no misspelling of a short name: no quadratic work on it either.
  if (given.empty() || given.size() > 64) return "";
  int best = INT_MAX;
  std::string_view nearest;
  bool tie = false;
  for (std::string_view name : names) {
    const int d = editDistance(given, name);
    if (d < best) {
      best = d;
      nearest = name;
      tie = false;
    } else if (d == best) {
      tie = true;
    }
  }
  // A name of one or two letters is no misspelling of another: only its case may differ.
  const std::size_t shorter = std::min(given.size(), nearest.size());
  const int allowed = shorter <= 2 ? 0 : shorter <= 4 ? 1 : 2;
  if (best > allowed || tie || given == nearest) return "";
  return " (did you mean '" + printable(nearest, 40) + "'?)";
}

}  // namespace a3
