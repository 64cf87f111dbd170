#include "io/mesh_limits.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "core/error.h"

namespace fcd {

namespace {

std::string gib(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GiB", static_cast<double>(bytes) / (1ull << 30));
  return buf;
}

}  // namespace

std::uint64_t meshFileLimitBytes() {
  return memoryBudgetBytes() / 8;
}

std::uint64_t memoryBudgetBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  std::uint64_t budget = pages > 0 && page > 0
                             ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
                             : std::uint64_t{1} << 32;  // unknown: assume a small machine
  struct rlimit lim {};
  if (::getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
    budget = std::min<std::uint64_t>(budget, lim.rlim_cur);
  return budget;
}

void checkElementCount(std::uint64_t count, std::uint64_t min_bytes_each, std::uint64_t file_bytes,
                       const std::string& what, const std::string& label) {
  if (count > kMaxMeshElements)
    fail(ErrorKind::DataInvalid, label,
         std::to_string(count) + " " + what + " exceed the limit of " +
             std::to_string(kMaxMeshElements));
  if (min_bytes_each > 0 && count > file_bytes / min_bytes_each)
    fail(ErrorKind::DataInvalid, label,
         "the file claims " + std::to_string(count) + " " + what + " but its " +
             std::to_string(file_bytes) + " bytes cannot hold them (truncated or corrupt)");
}

void checkMemory(std::uint64_t bytes, const std::string& what, const std::string& label) {
  const std::uint64_t budget = memoryBudgetBytes();
  if (bytes > budget)
    fail(ErrorKind::DataInvalid, label,
         what + " needs about " + gib(bytes) + " of memory, more than this machine's " +
             gib(budget));
}

}  // namespace fcd
