#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace fcd {

std::string temporaryPathFor(const std::string& final_path) {
  const std::filesystem::path p(final_path);
  return (p.parent_path() / ("." + p.filename().string() + ".tmp-" + std::to_string(::getpid())))
      .string();
}

void writeFileAtomic(const std::string& final_path, std::string_view bytes) {
  const std::string tmp = temporaryPathFor(final_path);
  // A stale temporary (or a symlink planted under its name) is removed, never written through:
  // O_EXCL | O_NOFOLLOW create a fresh file or fail. rename() then replaces the final name
  // itself, so an existing symlink there is replaced, not followed.
  ::unlink(tmp.c_str());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) fail(ErrorKind::CannotCreate, final_path, std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      ::unlink(tmp.c_str());
      fail(ErrorKind::IoError, final_path, std::string("write failed: ") + std::strerror(err));
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(ErrorKind::IoError, final_path, std::string("write failed: ") + std::strerror(err));
  }
  if (std::rename(tmp.c_str(), final_path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(ErrorKind::IoError, final_path, std::string("rename failed: ") + std::strerror(err));
  }
}

}  // namespace fcd
