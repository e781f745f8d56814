#include "output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

#include "scene/printable.h"

namespace a3::io {

namespace {

// The temporaries a signal handler must remove: fixed storage, since the handler may only
// call async-signal-safe functions (unlink, signal, raise) and read plain memory.
constexpr int kSlots = 16;
constexpr std::size_t kPathBytes = 4096;
char gTemporary[kSlots][kPathBytes];
volatile std::sig_atomic_t gUsed[kSlots];

int reserveSlot(const std::string& path) {
  if (path.size() >= kPathBytes) return -1;
  for (int k = 0; k < kSlots; ++k) {
    if (gUsed[k]) continue;
    std::memcpy(gTemporary[k], path.c_str(), path.size() + 1);
    gUsed[k] = 1;  // set after the path is complete
    return k;
  }
  return -1;  // more outputs than slots: still written safely, only not cleaned on a signal
}

void releaseSlot(int k) {
  if (k >= 0) gUsed[k] = 0;
}

// The program's name for the handler's one line, set by removeTemporariesOnSignals.
const char* gProgram = "a3";

// The terminating signals the handler catches, with their names (strsignal is not
// async-signal-safe). SIGPIPE ends a run quietly, as a pipe's reader closing it expects.
struct Caught {
  int sig;
  const char* name;
};
constexpr Caught kCaught[] = {{SIGINT, "SIGINT"},   {SIGTERM, "SIGTERM"},     {SIGHUP, "SIGHUP"},
                              {SIGQUIT, "SIGQUIT"}, {SIGUSR1, "SIGUSR1"},     {SIGUSR2, "SIGUSR2"},
                              {SIGALRM, "SIGALRM"}, {SIGVTALRM, "SIGVTALRM"}, {SIGPROF, "SIGPROF"},
                              {SIGXCPU, "SIGXCPU"}, {SIGPIPE, nullptr}};

void say(const char* text) {
  std::size_t n = std::strlen(text);
  while (n > 0) {
    const ssize_t w = ::write(STDERR_FILENO, text, n);
    if (w <= 0) return;
    text += w;
    n -= static_cast<std::size_t>(w);
  }
}

extern "C" void removeTemporariesAndDie(int sig) {
  for (int k = 0; k < kSlots; ++k)
    if (gUsed[k]) ::unlink(gTemporary[k]);
  for (const Caught& c : kCaught)
    if (c.sig == sig && c.name) {
      say(gProgram);
      say(": stopped by ");
      say(c.name);
      say("; no unfinished output is left\n");
    }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

namespace {

// What a path finally names: its symbolic links followed, a relative target taken from the
// link's folder, at most 40 as the kernel does (a loop is then left to open to report). A link
// into /proc or /dev/fd (/dev/stdout is one) names an open file, not a place: it is returned
// as it is, and `special` set, so that it is written through, never renamed over.
std::string finalTarget(const std::string& path, bool& special) {
  namespace fs = std::filesystem;
  special = path.rfind("/proc/", 0) == 0 || path.rfind("/dev/fd/", 0) == 0;
  if (special) return path;
  fs::path p(path);
  for (int links = 0; links < 40; ++links) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) break;
    std::error_code ec;
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) break;
    const std::string text = to.string();
    if (text.rfind("/proc/", 0) == 0 || text.rfind("/dev/fd/", 0) == 0) {
      special = true;
      return text;
    }
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p.string();
}

// The descriptor an open-file path names (/proc/self/fd/N, /dev/fd/N, which /dev/stdout and
// /dev/stderr lead to), or -1.
int descriptorOf(const std::string& target) {
  for (const char* prefix : {"/proc/self/fd/", "/dev/fd/"}) {
    const std::size_t n = std::strlen(prefix);
    if (target.compare(0, n, prefix) != 0 || target.size() == n || target.size() > n + 9) continue;
    int fd = 0;
    for (std::size_t k = n; k < target.size(); ++k) {
      if (target[k] < '0' || target[k] > '9') return -1;
      fd = 10 * fd + (target[k] - '0');
    }
    return fd;
  }
  return -1;
}

// The temporary's name beside `target`: ".NAME.tmp-PID-N", or ".a3-PID-N.tmp" where that
// would exceed the file system's longest name.
std::string temporaryName(const std::string& target, int n) {
  namespace fs = std::filesystem;
  const fs::path p(target);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() + "/" : "";
  const std::string tail = "-" + std::to_string(::getpid()) + "-" + std::to_string(n);
  const std::string name = "." + p.filename().string() + ".tmp" + tail;
  const long longest = ::pathconf(dir.empty() ? "." : dir.c_str(), _PC_NAME_MAX);
  if (name.size() <= static_cast<std::size_t>(longest > 0 ? longest : 255)) return dir + name;
  return dir + ".a3" + tail + ".tmp";
}

}  // namespace

OutputFile::OutputFile(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  if (path_.empty()) fail(ENOENT);
  bool special = false;
  target_ = finalTarget(path_, special);
  struct stat st {};
  const bool exists = ::stat(target_.c_str(), &st) == 0;
  if (special || (exists && !S_ISREG(st.st_mode))) {
    if (exists && S_ISDIR(st.st_mode)) fail(EISDIR);
    // A device, a pipe, an open file (/dev/stdout): there is nothing to replace, write to it
    // as it is; one of this process's descriptors through a copy of it, at its offset (so
    // that `--csv /dev/stdout > file` appends to what stdout writes, as a shell would).
    if (const int fd = descriptorOf(target_); fd >= 0) {
      const int copy = ::fcntl(fd, F_DUPFD_CLOEXEC, 3);
      if (copy < 0) fail(errno);
      openStream(copy);
      return;
    }
    file_ = std::fopen(path_.c_str(), "wb");
    if (!file_) fail(errno);
    return;
  }
  // A file the user may not write (the check open would make) is not replaced either, even
  // where the folder would let a rename do it.
  if (exists && ::faccessat(AT_FDCWD, target_.c_str(), W_OK, AT_EACCESS) != 0) fail(errno);
  for (int n = 0;; ++n) {
    temporary_ = temporaryName(target_, n);
    // O_EXCL: never reuse a file that is there; mode 0666 less the umask, as fopen would give.
    const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      slot_ = reserveSlot(temporary_);
      // The file it replaces keeps its mode, and (where the user may give it) its owner.
      if (exists && ((::geteuid() == 0 && ::fchown(fd, st.st_uid, st.st_gid) != 0) ||
                     ::fchmod(fd, st.st_mode & 07777) != 0)) {
        const int err = errno;
        ::close(fd);
        fail(err);
      }
      openStream(fd);
      return;
    }
    if (errno != EEXIST || n > 100) {
      const int err = errno;
      temporary_.clear();
      fail(err);
    }
  }
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::write(const void* data, std::size_t size) {
  if (std::fwrite(data, 1, size, file_) != size) fail(errno);
}

void OutputFile::check() {
  if (file_ && std::ferror(file_)) fail(errno ? errno : EIO);
}

void OutputFile::commit() {
  if (!file_) return;
  errno = 0;
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail(errno ? errno : EIO);
  // The data must be on the disk before the name points at it: a crash after the rename must
  // not leave an empty file under the final name. fsync fails on pipes and terminals: only
  // regular files are synced.
  if (!temporary_.empty() && ::fsync(::fileno(file_)) != 0) fail(errno);
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) fail(errno);
  if (temporary_.empty()) return;
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) fail(errno);
  releaseSlot(slot_);
  slot_ = -1;
  temporary_.clear();
}

void OutputFile::openStream(int fd) {
  file_ = ::fdopen(fd, "wb");
  if (file_) return;
  const int err = errno;
  ::close(fd);
  fail(err);
}

void OutputFile::fail(int error) {
  discard();
  throw OutputError("cannot write " + what_ + " '" + printable(path_, 1024) +
                    "': " + std::strerror(error));
}

void OutputFile::discard() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
  releaseSlot(slot_);
  slot_ = -1;
}

void removeTemporariesOnSignals(const char* program) {
  gProgram = program;
  for (const Caught& c : kCaught) {
    // A signal the parent had ignored (nohup, a background job) stays ignored.
    struct sigaction old {};
    if (::sigaction(c.sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction sa {};
    sa.sa_handler = removeTemporariesAndDie;
    sigemptyset(&sa.sa_mask);
    ::sigaction(c.sig, &sa, nullptr);
  }
  // Beyond the file-size limit a write fails with EFBIG instead of killing the process: the
  // output reports it, and its temporary goes, like any other failed write.
  std::signal(SIGXFSZ, SIG_IGN);
}

std::string finalPath(const std::string& path) {
  bool special = false;
  return finalTarget(path, special);
}

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec) && !ec) return true;
  // A link to a file not yet written (an output's target) is followed here: the file system
  // follows no dangling link.
  const auto norm = [](const std::string& s) {
    std::error_code e;
    return std::filesystem::weakly_canonical(std::filesystem::absolute(finalPath(s), e), e);
  };
  return norm(a) == norm(b);
}

}  // namespace a3::io
