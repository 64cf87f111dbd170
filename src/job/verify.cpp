#include "job/verify.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "core/cancel.h"
#include "core/checksum.h"
#include "fsys/dir.h"

namespace fcd {

std::optional<FileSum> sumFile(const Dir& dir, const std::string& name,
                               const std::atomic<int>* cancel) {
  const int fd = ::openat(dir.fd(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  Checksum sum;
  FileSum out;
  std::string buffer(std::size_t{1} << 20, '\0');
  for (;;) {
    throwIfCancelled(cancel);
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::nullopt;
    if (n == 0) break;
    sum.update(std::string_view(buffer.data(), static_cast<std::size_t>(n)));
    out.bytes += static_cast<std::uint64_t>(n);
  }
  out.checksum = sum.hex();
  return out;
}

bool bytesMatch(const Dir& dir, const std::string& name, std::uint64_t offset, std::uint64_t bytes,
                const std::string& checksum) {
  const int fd = ::openat(dir.fd(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return false;
  std::string buffer(static_cast<std::size_t>(bytes), '\0');
  std::size_t done = 0;
  while (done < buffer.size()) {
    const ssize_t n =
        ::pread(fd, buffer.data() + done, buffer.size() - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;  // an error, or the file ends first
    done += static_cast<std::size_t>(n);
  }
  return checksumHex(buffer) == checksum;
}

bool fileMatches(const Dir& dir, const ManifestEntry& entry, const std::atomic<int>* cancel) {
  const auto st = dir.stat(entry.file);
  if (!st || !S_ISREG(st->st_mode) || static_cast<std::uint64_t>(st->st_size) != entry.bytes)
    return false;
  const std::optional<FileSum> sum = sumFile(dir, entry.file, cancel);
  return sum && sum->bytes == entry.bytes && sum->checksum == entry.checksum;
}

}  // namespace fcd
