#include "fsys/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "fsys/dir.h"
#include "fsys/temp_name.h"

namespace fcd {

AtomicFile::AtomicFile(const Dir& dir, std::string name)
    : dir_(dir), name_(std::move(name)), tmp_(temporaryName(name_)) {
  fd_ =
      ::openat(dir_.fd(), tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int err = errno;
    tmp_.clear();
    fail(ErrorKind::CannotCreate, dir_.pathOf(name_), std::strerror(err));
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) dir_.remove(tmp_);
}

void AtomicFile::failed(const char* what, int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!tmp_.empty()) dir_.remove(tmp_);
  tmp_.clear();
  fail(ErrorKind::IoError, dir_.pathOf(name_),
       std::string(what) + " failed: " + std::strerror(err));
}

void AtomicFile::write(std::string_view bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) failed("write", n < 0 ? errno : ENOSPC);
    done += static_cast<size_t>(n);
  }
}

void AtomicFile::close(bool durable) {
  if (fd_ < 0) return;
  if (durable && ::fsync(fd_) != 0) failed("write", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) failed("write", errno);
}

void AtomicFile::publish() {
  close();
  if (::renameat(dir_.fd(), tmp_.c_str(), dir_.fd(), name_.c_str()) != 0) failed("rename", errno);
  tmp_.clear();
}

void writeFileAtomic(const std::string& path, std::string_view bytes) {
  const std::filesystem::path p(path);
  const Dir dir(p.parent_path().empty() ? "." : p.parent_path().string());
  AtomicFile file(dir, p.filename().string());
  file.write(bytes);
  file.publish();
}

}  // namespace fcd
