#include "fsys/stale_temporaries.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ctime>
#include <string>
#include <vector>

#include "fsys/dir.h"
#include "fsys/temp_name.h"

namespace fcd {

void removeStaleTemporaries(const Dir& dir) noexcept {
  const int fd = ::openat(dir.fd(), ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  DIR* d = ::fdopendir(fd);
  if (!d) {
    ::close(fd);
    return;
  }
  std::vector<std::string> stale;
  const std::time_t now = std::time(nullptr);
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    const auto owner = parseTemporaryName(name);
    if (!owner) continue;
    const auto st = dir.stat(name);
    if (st && isStaleTemporary(*owner, st->st_mtime, now)) stale.push_back(name);
  }
  ::closedir(d);
  for (const std::string& name : stale) dir.remove(name);
}

}  // namespace fcd
