#include "job/output_checks.h"

#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"

namespace fcd {

namespace fs = std::filesystem;

void checkOutputFolder(const std::string& dir) {
  if (dir.empty()) fail(ErrorKind::CannotCreate, "-o", "no output folder given");
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0)
    fail(ErrorKind::CannotCreate, dir, "output folder does not exist (create it first)");
  if (!S_ISDIR(st.st_mode)) fail(ErrorKind::CannotCreate, dir, "output path is not a folder");
  struct statvfs vfs {};
  if (::statvfs(dir.c_str(), &vfs) == 0 && (vfs.f_flag & ST_RDONLY))
    fail(ErrorKind::CannotCreate, dir, "output folder is on a read-only file system");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    fail(ErrorKind::CannotCreate, dir, "output folder is not writable");
}

namespace {

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

}  // namespace

void checkOutputPaths(const std::vector<std::string>& paths, const std::string& out_dir,
                      const std::vector<std::string>& inputs, bool overwrite) {
  std::error_code ec;
  const fs::path folder = fs::canonical(out_dir, ec);
  if (ec)
    fail(ErrorKind::CannotCreate, out_dir, "output folder cannot be resolved: " + ec.message());
  std::set<std::string> seen;
  fs::path checked_parent;  // every output usually shares one parent: resolve it once
  for (const std::string& path : paths) {
    const fs::path p(path);
    const std::string name = p.filename().string();
    bool inside = !name.empty() && name != "." && name != ".." &&
                  name.find('\0') == std::string::npos;
    if (inside && p.parent_path() != checked_parent) {
      inside = fs::canonical(p.parent_path(), ec) == folder && !ec;
      if (inside) checked_parent = p.parent_path();
    }
    if (!inside)
      fail(ErrorKind::CannotCreate, path, "output would be written outside the output folder");
    if (!seen.insert(name).second)
      fail(ErrorKind::Usage, path, "two outputs would get the same name (add {frame} to --name)");
    for (const std::string& input : inputs)
      if (sameFile(path, input))
        fail(ErrorKind::CannotCreate, path, "output would overwrite the input file " + input);
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) continue;  // does not exist yet
    if (!S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
      fail(ErrorKind::CannotCreate, path,
           "output name is taken by a folder, FIFO, socket or device (only files are replaced)");
    if (!overwrite)
      fail(ErrorKind::CannotCreate, path, "output exists (use --overwrite to replace it)");
  }
}

void checkFrameCount(const FrameRange& range) {
  if (range.step < 1 || range.end < range.start)
    fail(ErrorKind::DataInvalid, "frames", "the frame range is empty");
  const long long count = (static_cast<long long>(range.end) - range.start) / range.step + 1;
  if (count > kMaxFramesPerRun)
    fail(ErrorKind::DataInvalid, "frames",
         std::to_string(count) + " frames exceed the limit of " + std::to_string(kMaxFramesPerRun) +
             " per run");
}

void checkFrameFinite(int frame, std::span<const Vec3> positions, std::span<const Vec3> normals) {
  auto finite = [](const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  for (size_t i = 0; i < positions.size(); ++i)
    if (!finite(positions[i]))
      fail(ErrorKind::DataInvalid, "frame " + std::to_string(frame),
           "the deformation of vertex " + std::to_string(i + 1) +
               " is not a finite number (the description's values are too extreme)");
  for (size_t i = 0; i < normals.size(); ++i)
    if (!finite(normals[i]))
      fail(ErrorKind::DataInvalid, "frame " + std::to_string(frame),
           "deformed normal " + std::to_string(i + 1) + " is not a finite number");
}

void removeOutputs(const std::vector<std::string>& files) {
  for (const std::string& f : files) ::unlink(f.c_str());
}

}  // namespace fcd
