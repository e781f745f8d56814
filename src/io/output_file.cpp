#include "output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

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

extern "C" void removeTemporariesAndDie(int sig) {
  for (int k = 0; k < kSlots; ++k)
    if (gUsed[k]) ::unlink(gTemporary[k]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

OutputFile::OutputFile(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  struct stat st {};
  if (path_.empty()) {
    errno = ENOENT;
    fail(errno);
  }
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) fail(EISDIR);
    // A device or pipe: there is nothing to replace, write to it as it is.
    file_ = std::fopen(path_.c_str(), "wb");
    if (!file_) fail(errno);
    return;
  }
  const std::filesystem::path p(path_);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() + "/" : "";
  const std::string stem = dir + "." + p.filename().string() + ".tmp-" + std::to_string(::getpid());
  for (int n = 0;; ++n) {
    temporary_ = stem + "-" + std::to_string(n);
    // O_EXCL: never reuse a file that is there; mode 0666 less the umask, as fopen would give.
    const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      slot_ = reserveSlot(temporary_);
      file_ = ::fdopen(fd, "wb");
      if (!file_) {
        const int err = errno;
        ::close(fd);
        fail(err);
      }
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
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) fail(errno);
  releaseSlot(slot_);
  slot_ = -1;
  temporary_.clear();
}

void OutputFile::fail(int error) {
  discard();
  throw OutputError("cannot write " + what_ + " '" + path_ + "': " + std::strerror(error));
}

void OutputFile::discard() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
  releaseSlot(slot_);
  slot_ = -1;
}

void removeTemporariesOnSignals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    // A signal the parent had ignored (nohup, a background job) stays ignored.
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction sa {};
    sa.sa_handler = removeTemporariesAndDie;
    sigemptyset(&sa.sa_mask);
    ::sigaction(sig, &sa, nullptr);
  }
}

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec) && !ec) return true;
  const auto norm = [](const std::string& s) {
    std::error_code e;
    return std::filesystem::weakly_canonical(std::filesystem::absolute(s, e), e);
  };
  return norm(a) == norm(b);
}

}  // namespace a3::io
