#include "fsys/shared_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "fsys/dir.h"

namespace fcd {

SharedFile::SharedFile(const Dir& dir, std::string name, std::uint64_t size, bool& created)
    : dir_(dir), name_(std::move(name)) {
  created = false;
  fd_ = ::openat(dir_.fd(), name_.c_str(), O_RDWR | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  struct stat st {};
  if (fd_ >= 0 && (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode))) {
    ::close(fd_);
    fd_ = -1;
    fail(ErrorKind::CannotCreate, dir_.pathOf(name_), "is not a regular file");
  }
  if (fd_ < 0 && errno == ELOOP) dir_.remove(name_);  // a symlink: removed, never followed
  if (fd_ < 0) {
    fd_ = ::openat(dir_.fd(), name_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                   0644);
    if (fd_ < 0) fail(ErrorKind::CannotCreate, dir_.pathOf(name_), std::strerror(errno));
    created = true;
    st.st_size = -1;
  }
  if (static_cast<std::int64_t>(st.st_size) != static_cast<std::int64_t>(size)) {
    // Cut or extended to its size; what it held stays where it was, for the caller to check.
    // A file made here that cannot be sized (a full disk, a file-size limit) is removed.
    const auto failSizing = [&](const char* what, int err) {
      if (created) dir_.remove(name_);
      failIo(what, err);
    };
    if (::ftruncate(fd_, static_cast<off_t>(size)) != 0) failSizing("cannot size the file", errno);
    if (const int err = ::posix_fallocate(fd_, 0, static_cast<off_t>(size)); err != 0)
      if (err != EINVAL && err != EOPNOTSUPP) failSizing("cannot reserve the file's blocks", err);
  }
  if (::fstat(fd_, &st) != 0) failIo("cannot stat the file", errno);
  ino_ = st.st_ino;
  dev_ = st.st_dev;
}

SharedFile::~SharedFile() {
  if (fd_ >= 0) ::close(fd_);
}

void SharedFile::writeAt(std::uint64_t offset, std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n =
        ::pwrite(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) failIo("write failed", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
}

std::string SharedFile::readAt(std::uint64_t offset, std::size_t n) const {
  std::string out(n, '\0');
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::pread(fd_, out.data() + got, n - got, static_cast<off_t>(offset + got));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) failIo("read failed", errno);
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  out.resize(got);
  return out;
}

void SharedFile::sync() {
  if (::fsync(fd_) != 0) failIo("write failed", errno);
}

bool SharedFile::isCurrent() const {
  const auto st = dir_.stat(name_);
  return st && st->st_ino == ino_ && st->st_dev == dev_;
}

void SharedFile::failIo(const std::string& what, int err) const {
  fail(ErrorKind::IoError, dir_.pathOf(name_), what + ": " + std::strerror(err));
}

}  // namespace fcd
