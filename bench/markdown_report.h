#pragma once
// A benchmark's Markdown report: each piece printed as soon as it is measured (a long run
// shows its progress), and the whole written to a file at the end.

#include <cstdio>
#include <string>

namespace a3::bench {

/// v printed with the printf format f (a number in a report).
inline std::string fmt(double v, const char* f = "%.3g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

class MarkdownReport {
 public:
  /// Prints `text` at once and keeps it for write().
  void emit(const std::string& text) {
    std::fputs(text.c_str(), stdout);
    std::fflush(stdout);
    text_ += text;
  }
  /// Writes everything emitted to `path` (nothing when `path` is empty). False, with a message
  /// naming `program` and the path on stderr, when the file cannot be written.
  bool write(const std::string& path, const char* program) const {
    if (path.empty()) return true;
    std::FILE* f = std::fopen(path.c_str(), "w");
    const bool written = f && std::fputs(text_.c_str(), f) >= 0;
    if (f && std::fclose(f) == 0 && written) return true;
    std::fprintf(stderr, "%s: cannot write %s\n", program, path.c_str());
    return false;
  }

 private:
  std::string text_;
};

}  // namespace a3::bench
