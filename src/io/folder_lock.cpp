#include "folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "output_file.h"
#include "scene/printable.h"

namespace a3::io {

FolderLock::FolderLock(const std::string& folder, const std::string& option) : folder_(folder) {
  const std::string named = option + " '" + printable(folder, 1024) + "'";
  fd_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0)
    throw OutputError("cannot open the folder of " + named + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int err = errno;
  ::close(fd_);
  fd_ = -1;
  if (err == EWOULDBLOCK)
    throw OutputError(named +
                      " is being written by another run; expected a folder no other run writes "
                      "(wait for it, or choose another)");
  throw OutputError("cannot lock the folder of " + named + ": " + std::strerror(err));
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace a3::io
