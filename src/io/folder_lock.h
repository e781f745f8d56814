#pragma once
// A folder held by one run: a numbered series (--frames, --obj) locks its folder for the whole
// run, so that a second run into the same folder is refused instead of mixing its files in.

#include <string>

namespace a3::io {

class FolderLock {
 public:
  /// Takes the folder's lock (flock, released when the process ends, however it ends); throws
  /// OutputError naming `option` and the folder when another process holds it or the folder
  /// cannot be opened.
  FolderLock(const std::string& folder, const std::string& option);
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_), folder_(std::move(other.folder_)) {
    other.fd_ = -1;
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  FolderLock& operator=(FolderLock&&) = delete;

  const std::string& folder() const { return folder_; }

 private:
  int fd_ = -1;
  std::string folder_;
};

}  // namespace a3::io
