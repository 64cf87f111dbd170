#include "fsys/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/error.h"
#include "fsys/dir.h"

namespace fcd {

FolderLock::FolderLock(const Dir& dir)
    : fd_(::openat(dir.fd(), ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
  if (fd_ < 0)
    fail(ErrorKind::IoError, dir.path(), std::string("cannot lock: ") + std::strerror(errno));
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno != EINTR) {
      const int err = errno;
      ::close(fd_);
      fail(ErrorKind::IoError, dir.path(), std::string("cannot lock: ") + std::strerror(err));
    }
  }
}

FolderLock::~FolderLock() {
  ::close(fd_);
}

}  // namespace fcd
