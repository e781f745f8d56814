#pragma once
// Reading numbers from the command line: every value checked whole (no silent clamping, no
// empty value taken for 0), every problem one line naming the option, what was found and what
// is accepted.

#include <stdexcept>
#include <string>

namespace a3::app {

/// A bad command-line value; what() is the one-line message.
struct BadArgument : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// text as a whole number from lo to hi, in decimal digits (an optional '-'); else BadArgument
/// "OPTION 'TEXT' ...; expected WHAT from lo to hi" (WHAT: "a whole number of steps").
long parseWhole(const std::string& option, const std::string& text, long lo, long hi,
                const std::string& what);

/// text as a finite number (strtod's syntax, nothing before or after it); else BadArgument
/// "OPTION 'TEXT' ...; expected EXPECTED". Ranges are for the caller to check.
double parseFinite(const std::string& option, const std::string& text, const std::string& expected);

/// Refuses (BadArgument) a picture's path whose name has an extension other than ".png" (any
/// case): a3 writes PNG only, and a file called out.jpg holding a PNG misleads whoever opens
/// it. A name without one (/dev/stdout, a FIFO) is taken.
void requirePngName(const std::string& option, const std::string& path);

}  // namespace a3::app
