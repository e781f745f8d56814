#pragma once
// A printf pattern of up to three numbers as a std::string, for the HUD's and the legends' lines.

#include <cstdio>
#include <string>

namespace a3::app {

/// The pattern with a, b and c (doubles) filled in, cut at 255 characters.
inline std::string printfText(const char* pattern, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, pattern, a, b, c);
  return buf;
}

}  // namespace a3::app
