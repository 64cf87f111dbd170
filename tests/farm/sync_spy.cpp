// LD_PRELOAD spy for tests/farm/durability.sh: logs each call that flushes to disk (fsync,
// fdatasync, syncfs, sync, sync_file_range) and each pwrite, with the path of its descriptor,
// to $FCD_SYNC_LOG ("call bytes path" a line), then makes the real call. It sees what the
// program asks of the kernel, without strace.
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/types.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace {

void logCall(const char* call, long long bytes, int fd) {
  const char* log = std::getenv("FCD_SYNC_LOG");
  if (!log) return;
  char link[64], path[4096] = "-";
  if (fd >= 0) {
    std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    const ssize_t n = ::readlink(link, path, sizeof path - 1);
    path[n > 0 ? n : 0] = '\0';
  }
  char line[4200];
  const int len = std::snprintf(line, sizeof line, "%s %lld %s\n", call, bytes, path);
  const int out = ::open(log, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (out < 0) return;
  if (::write(out, line, static_cast<size_t>(len)) < 0) {
  }
  ::close(out);
}

template <typename F>
F real(const char* name) {
  return reinterpret_cast<F>(::dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

int fsync(int fd) {
  logCall("fsync", 0, fd);
  return real<int (*)(int)>("fsync")(fd);
}
int fdatasync(int fd) {
  logCall("fdatasync", 0, fd);
  return real<int (*)(int)>("fdatasync")(fd);
}
int syncfs(int fd) {
  logCall("syncfs", 0, fd);
  return real<int (*)(int)>("syncfs")(fd);
}
void sync() {
  logCall("sync", 0, -1);
  real<void (*)()>("sync")();
}
int sync_file_range(int fd, off64_t offset, off64_t nbytes, unsigned int flags) {
  logCall("sync_file_range", static_cast<long long>(nbytes), fd);
  return real<int (*)(int, off64_t, off64_t, unsigned int)>("sync_file_range")(fd, offset, nbytes,
                                                                               flags);
}
ssize_t pwrite(int fd, const void* buf, size_t n, off_t offset) {
  logCall("pwrite", static_cast<long long>(n), fd);
  return real<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite")(fd, buf, n, offset);
}
ssize_t pwrite64(int fd, const void* buf, size_t n, off64_t offset) {
  logCall("pwrite", static_cast<long long>(n), fd);
  return real<ssize_t (*)(int, const void*, size_t, off64_t)>("pwrite64")(fd, buf, n, offset);
}

}  // extern "C"
