#include "fsys/dir.h"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "fsys/atomic_file.h"

namespace fcd {

Dir::Dir(const std::string& path, Access access) : path_(path) {
  const ErrorKind missing =
      access == Access::Read ? ErrorKind::InputMissing : ErrorKind::CannotCreate;
  if (path.empty()) fail(missing, "-o", "no output folder given");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    fail(missing, path,
         access == Access::Read ? "folder does not exist"
                                : "output folder does not exist (create it first)");
  if (!S_ISDIR(st.st_mode)) fail(missing, path, "is not a folder");
  fd_ = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) fail(missing, path, std::strerror(errno));
  if (access == Access::Read) return;
  struct statvfs vfs {};
  if (::fstatvfs(fd_, &vfs) == 0 && (vfs.f_flag & ST_RDONLY)) {
    ::close(fd_);
    fail(ErrorKind::CannotCreate, path, "output folder is on a read-only file system");
  }
  if (::faccessat(fd_, ".", W_OK | X_OK, 0) != 0) {
    ::close(fd_);
    fail(ErrorKind::CannotCreate, path, "output folder is not writable");
  }
}

Dir::~Dir() {
  if (fd_ >= 0) ::close(fd_);
}

std::string Dir::pathOf(const std::string& name) const {
  return (std::filesystem::path(path_) / name).string();
}

std::optional<struct stat> Dir::stat(const std::string& name) const {
  struct stat st {};
  if (::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return std::nullopt;
  return st;
}

std::optional<std::string> Dir::read(const std::string& name, std::uint64_t max_bytes) const {
  const int fd = ::openat(fd_, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return std::nullopt;
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    fail(ErrorKind::DataInvalid, pathOf(name), "file is too large");
  }
  std::string data(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0;
  while (got < data.size()) {
    const ssize_t n = ::read(fd, data.data() + got, data.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // shrank while read: what was there is what is checked
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  data.resize(got);
  return data;
}

void Dir::rename(const std::string& from, const std::string& to) const {
  if (::renameat(fd_, from.c_str(), fd_, to.c_str()) != 0)
    fail(ErrorKind::IoError, pathOf(to), std::string("rename failed: ") + std::strerror(errno));
}

void Dir::remove(const std::string& name) const noexcept {
  ::unlinkat(fd_, name.c_str(), 0);
}

void Dir::sync() const {
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS)
    fail(ErrorKind::IoError, path_, std::string("cannot sync the folder: ") + std::strerror(errno));
}

void Dir::syncAll() const {
  ::syncfs(fd_);
}

void writeFileDurably(const Dir& dir, const std::string& name, std::string_view bytes) {
  AtomicFile file(dir, name);
  file.write(bytes);
  file.close(true);
  file.publish();
  dir.sync();
}

}  // namespace fcd
