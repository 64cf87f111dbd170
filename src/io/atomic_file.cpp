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

AtomicFile::AtomicFile(std::string final_path)
    : final_(std::move(final_path)), tmp_(temporaryPathFor(final_)) {
  // A stale temporary (or a symlink planted under its name) is removed, never written through:
  // O_EXCL | O_NOFOLLOW create a fresh file or fail. rename() then replaces the final name
  // itself, so an existing symlink there is replaced, not followed.
  ::unlink(tmp_.c_str());
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(ErrorKind::CannotCreate, final_, std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFile::failed(const char* what, int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(tmp_.c_str());
  tmp_.clear();
  fail(ErrorKind::IoError, final_, std::string(what) + " failed: " + std::strerror(err));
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

void AtomicFile::commit() {
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) failed("write", errno);
  if (std::rename(tmp_.c_str(), final_.c_str()) != 0) failed("rename", errno);
  tmp_.clear();
}

void writeFileAtomic(const std::string& final_path, std::string_view bytes) {
  AtomicFile file(final_path);
  file.write(bytes);
  file.commit();
}

}  // namespace fcd
