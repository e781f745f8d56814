#include "arguments.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "scene/printable.h"

namespace a3::app {

namespace {
std::string quoted(const std::string& text) { return "'" + printable(text, 40) + "'"; }
}  // namespace

long parseWhole(const std::string& option, const std::string& text, long lo, long hi,
                const std::string& what) {
  const std::string expected =
      "; expected " + what + " from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (text.empty()) throw BadArgument(option + ": an empty value" + expected);
  std::size_t i = text[0] == '-' ? 1 : 0;
  bool digits = i < text.size();
  for (std::size_t k = i; k < text.size(); ++k)
    digits = digits && std::isdigit(static_cast<unsigned char>(text[k]));
  if (!digits) throw BadArgument(option + " " + quoted(text) + " is not a whole number" + expected);
  // strtol saturates on overflow and says so in errno: too large either way.
  errno = 0;
  const long x = std::strtol(text.c_str(), nullptr, 10);
  if (errno == ERANGE || x > hi)
    throw BadArgument(option + " " + quoted(text) + " is too large" + expected);
  if (x < 0 && lo >= 0) throw BadArgument(option + " " + text + " is negative" + expected);
  if (x < lo)
    throw BadArgument(option + " " + text + (lo == 1 ? " is not positive" : " is too small") +
                      expected);
  return x;
}

double parseFinite(const std::string& option, const std::string& text,
                   const std::string& expected) {
  if (text.empty()) throw BadArgument(option + ": an empty value; expected " + expected);
  const char* begin = text.c_str();
  char* end = nullptr;
  const double x = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || std::isspace(static_cast<unsigned char>(text[0])))
    throw BadArgument(option + " " + quoted(text) + " is not a number; expected " + expected);
  if (!std::isfinite(x))
    throw BadArgument(option + " " + quoted(text) + " is not finite; expected " + expected);
  return x;
}

void requirePngName(const std::string& option, const std::string& path) {
  const std::string name = path.substr(path.find_last_of('/') + 1);
  const std::size_t dot = name.find_last_of('.');
  if (dot == std::string::npos || dot == 0) return;  // no extension (".hidden" is a name)
  std::string ext = name.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".png")
    throw BadArgument(option + " '" + printable(path, 1024) +
                      "': the picture is a PNG; expected a file name ending in .png");
}

}  // namespace a3::app
