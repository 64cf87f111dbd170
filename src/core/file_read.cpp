#include "core/file_read.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/error.h"

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace fcd {

void requireRegularFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(ErrorKind::InputMissing, path, std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail(ErrorKind::InputMissing, path, "is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    fail(ErrorKind::InputMissing, path, "is not a regular file (a FIFO, socket or device)");
}

std::string readFile(const std::string& path, std::uint64_t max_bytes) {
  requireRegularFile(path);
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) fail(ErrorKind::InputMissing, path, std::strerror(errno));
  struct stat st {};
  if (::fstat(fileno(f.get()), &st) != 0 || !S_ISREG(st.st_mode))
    fail(ErrorKind::InputMissing, path, "is not a regular file");
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
    fail(ErrorKind::DataInvalid, path,
         "file is too large (" + std::to_string(st.st_size) + " bytes, limit " +
             std::to_string(max_bytes) + ")");
  std::string data(static_cast<size_t>(st.st_size), '\0');
  const size_t got = data.empty() ? 0 : std::fread(data.data(), 1, data.size(), f.get());
  if (got != data.size() || std::ferror(f.get())) fail(ErrorKind::InputMissing, path, "read error");
  return data;
}

std::string checksumHex(std::string_view data) {
  const unsigned long long h = XXH64(data.data(), data.size(), 0);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  return buf;
}

}  // namespace fcd
