#pragma once
// Output files written whole or not at all: a failed or interrupted run leaves no truncated file.

#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace a3::io {

/// An output that could not be written; what() is one line naming the file and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file that appears at its path only when complete: the bytes go to a temporary file beside
/// the path's final target (its symbolic links followed, so a link stays a link and its target
/// is what changes; and the rename cannot cross file systems), which commit() closes, checks
/// and renames over that target, with the mode (and, for root, the owner) of the file it
/// replaces. Until then the target is untouched; an error, an exception or a signal
/// (removeTemporariesOnSignals) removes the temporary. A file the user may not write is
/// refused, as open would refuse it. A path that is not a regular file (a terminal, /dev/null,
/// a pipe, /dev/stdout) is written directly, every write checked, never renamed over.
class OutputFile {
 public:
  /// Creates the temporary file at once, so that a bad path is found before any work; throws
  /// OutputError "cannot write WHAT 'PATH': REASON".
  OutputFile(std::string path, std::string what);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The stream to write to. Errors are sticky: check() or commit() reports them.
  std::FILE* stream() { return file_; }
  void write(const void* data, std::size_t size);
  /// Throws OutputError if a write so far has failed.
  void check();
  /// Flushes, closes and renames into place; throws OutputError (and removes the temporary)
  /// if any of it failed.
  void commit();

  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(int error);
  /// Writes through fd from here on (fdopen); if that fails, closes fd and fails.
  void openStream(int fd);
  void discard();

  std::string path_, what_;
  std::string target_;     // what path_ finally names, its links followed
  std::string temporary_;  // beside target_; empty: writing the path directly
  std::FILE* file_ = nullptr;
  int slot_ = -1;  // in the signal handler's list of temporaries
};

/// Makes the terminating signals (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM,
/// SIGVTALRM, SIGPROF, SIGXCPU, SIGPIPE) remove every uncommitted temporary file, say so in one
/// line after `program` (SIGPIPE quietly), and end the process by the signal as it would have
/// (status 128 + N in a shell); SIGXFSZ is ignored, so that a write beyond the file-size limit
/// fails as an OutputError. Signals that were ignored when the program started stay ignored.
void removeTemporariesOnSignals(const char* program);

/// What path finally names: its symbolic links followed (dangling ones too), as an output
/// writes it.
std::string finalPath(const std::string& path);

/// Whether a and b name the same file: the same inode when both exist, else the same
/// normalized absolute path of their final targets (links followed, dangling ones too).
bool sameFile(const std::string& a, const std::string& b);

}  // namespace a3::io
