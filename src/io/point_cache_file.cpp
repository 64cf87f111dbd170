#include "io/point_cache_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"
#include "io/atomic_file.h"

namespace fcd {

void PointCacheFile::create(const std::string& final_path, std::uint64_t size) {
  discard();
  final_path_ = final_path;
  shared_ = false;
  temp_path_ = temporaryPathFor(final_path);
  fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    temp_path_.clear();
    fail(ErrorKind::CannotCreate, final_path, std::strerror(errno));
  }
  reserve(size);
}

void PointCacheFile::reserve(std::uint64_t size) {
  // The blocks are reserved now, so that a full disk fails the run before its first frame.
  if (const int err = ::posix_fallocate(fd_, 0, static_cast<off_t>(size)); err != 0)
    failIo("cannot size the file", err);
}

bool PointCacheFile::openShared(const std::string& shared_path, std::uint64_t size) {
  discard();
  final_path_ = shared_path;
  shared_ = true;
  fd_ = ::open(shared_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(ErrorKind::CannotCreate, shared_path, std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0) failIo("cannot stat the file", errno);
  if (static_cast<std::uint64_t>(st.st_size) == size) return false;
  if (::ftruncate(fd_, static_cast<off_t>(size)) != 0) failIo("cannot size the file", errno);
  reserve(size);
  return true;
}

void PointCacheFile::writeAt(std::uint64_t offset, std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n =
        ::pwrite(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) failIo("write failed", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
}

void PointCacheFile::commit() {
  // A shared file's frames are recorded in the manifest once committed, and other chunks trust
  // them: they must be on disk first. A whole-run file is only renamed, which a killed run
  // cannot tear.
  if (shared_ && ::fsync(fd_) != 0) failIo("write failed", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) failIo("write failed", errno);
  if (shared_) return;  // the job renames a shared file once every chunk is in
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) failIo("rename failed", errno);
  temp_path_.clear();
}

void PointCacheFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_path_.empty() && !shared_) ::unlink(temp_path_.c_str());
  temp_path_.clear();
}

void PointCacheFile::failIo(const std::string& what, int err) {
  const std::string path = final_path_;
  discard();
  fail(ErrorKind::IoError, path, what + ": " + std::strerror(err));
}

}  // namespace fcd
