#include "core/file_read.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"
#include "core/memory_pages.h"

namespace fcd {

namespace {

struct FileCloser {
  int fd;
  ~FileCloser() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

void requireRegularFile(const std::string& path) {
  if (path.empty()) fail(ErrorKind::InputMissing, "(empty path)", "no file name given");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(ErrorKind::InputMissing, path, std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail(ErrorKind::InputMissing, path, "is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    fail(ErrorKind::InputMissing, path, "is not a regular file (a FIFO, socket or device)");
}

namespace {

// The descriptor of |path| opened for reading, checked to be a regular file of at most
// |max_bytes|; its size in |size|.
int openChecked(const std::string& path, std::uint64_t max_bytes, std::size_t& size) {
  requireRegularFile(path);
  // O_NONBLOCK: should the path become a FIFO between the check and the open, open() must not
  // wait for a writer. The descriptor is checked again, so what is read is what was checked.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) fail(ErrorKind::InputMissing, path, std::strerror(errno));
  FileCloser guard{fd};  // closes it should a check fail
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    fail(ErrorKind::InputMissing, path, "is not a regular file");
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
    fail(ErrorKind::DataInvalid, path,
         "file is too large (" + std::to_string(st.st_size) + " bytes, limit " +
             std::to_string(max_bytes) + ")");
  guard.fd = -1;
  size = static_cast<std::size_t>(st.st_size);
  return fd;
}

}  // namespace

MappedFile::MappedFile(const std::string& path, std::uint64_t max_bytes) {
  std::size_t size = 0;
  FileCloser closer{openChecked(path, max_bytes, size)};
  if (size == 0) return;  // mmap cannot map nothing
  void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, closer.fd, 0);
  if (p == MAP_FAILED)
    fail(ErrorKind::InputMissing, path, std::string("cannot map: ") + std::strerror(errno));
  ::madvise(p, size, MADV_WILLNEED);
  data_ = static_cast<const char*>(p);
  size_ = size;
  fd_ = closer.fd;
  closer.fd = -1;
}

MappedFile::~MappedFile() {
  if (!data_) return;
  ::munmap(const_cast<char*>(data_), size_);
  ::close(fd_);
}

bool MappedFile::copy(std::string_view part, char* out) const {
  const auto base = reinterpret_cast<std::uintptr_t>(data_);
  const auto at = reinterpret_cast<std::uintptr_t>(part.data());
  if (!data_ || at < base || at + part.size() > base + size_) return false;
  auto offset = static_cast<off_t>(at - base);
  for (std::size_t got = 0; got < part.size();) {
    const ssize_t n = ::pread(fd_, out + got, part.size() - got, offset);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;  // an error, or the file shrank
    got += static_cast<std::size_t>(n);
    offset += n;
  }
  return true;
}

void MappedFile::release(std::string_view part) const {
  if (!data_ || part.empty()) return;
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto base = reinterpret_cast<std::uintptr_t>(data_);
  auto begin = reinterpret_cast<std::uintptr_t>(part.data());
  auto end = begin + part.size();
  if (begin < base || end > base + size_) return;  // not ours
  begin = (begin + page - 1) & ~(page - 1);        // whole pages of |part| only
  if (end != base + size_) end &= ~(page - 1);
  // A read-only private mapping of a file: dropped pages read back from the file if touched.
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
}

std::string readFile(const std::string& path, std::uint64_t max_bytes) {
  std::size_t size = 0;
  const FileCloser closer{openChecked(path, max_bytes, size)};
  const int fd = closer.fd;
  std::string data;
  data.reserve(size);
  adviseHugePages(data.data(), data.capacity());  // before the first touch: 512 times fewer faults
  data.resize(size);
  size_t got = 0;
  while (got < data.size()) {
    const ssize_t n = ::read(fd, data.data() + got, data.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      fail(ErrorKind::InputMissing, path, std::string("read error: ") + std::strerror(errno));
    if (n == 0) fail(ErrorKind::InputMissing, path, "the file shrank while it was read");
    got += static_cast<size_t>(n);
  }
  return data;
}

std::string readStream(std::istream& in, const std::string& label, std::uint64_t max_bytes) {
  std::string data;
  std::string block(std::size_t{1} << 20, '\0');
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto n = static_cast<std::uint64_t>(in.gcount());
    if (data.size() + n > max_bytes)
      fail(ErrorKind::DataInvalid, label,
           "more than the limit of " + std::to_string(max_bytes) +
               " bytes for a mesh (an eighth of the memory budget)");
    data.append(block.data(), static_cast<std::size_t>(n));
  }
  if (in.bad()) fail(ErrorKind::InputMissing, label, "read error");
  return data;
}

}  // namespace fcd
