#include "job/output_checks.h"

#include <sys/stat.h>

#include <cmath>
#include <set>

#include "core/error.h"
#include "fsys/dir.h"

namespace fcd {

void checkOutputNames(const Dir& dir, const std::vector<std::string>& names,
                      const std::vector<std::string>& inputs) {
  std::vector<std::pair<struct stat, std::string>> input_ids;
  for (const std::string& input : inputs) {
    struct stat st {};
    if (::stat(input.c_str(), &st) == 0) input_ids.emplace_back(st, input);
  }
  std::set<std::string> seen;
  for (const std::string& name : names) {
    const std::string path = dir.pathOf(name);
    if (!seen.insert(name).second)
      fail(ErrorKind::Usage, path, "two outputs would get the same name (add {frame} to --name)");
    struct stat target {};
    if (::fstatat(dir.fd(), name.c_str(), &target, 0) == 0)  // through a symlink: where it leads
      for (const auto& [id, input] : input_ids)
        if (target.st_dev == id.st_dev && target.st_ino == id.st_ino)
          fail(ErrorKind::CannotCreate, path, "output would overwrite the input file " + input);
    const auto st = dir.stat(name);
    if (st && !S_ISREG(st->st_mode) && !S_ISLNK(st->st_mode))
      fail(ErrorKind::CannotCreate, path,
           "output name is taken by a folder, FIFO, socket or device (only files are replaced)");
  }
}

void checkFrameCount(const FrameRange& range) {
  if (!(range.step > 0) || range.end < range.start)
    fail(ErrorKind::DataInvalid, "frames", "the frame range is empty");
  const std::size_t count = range.count();
  if (count > static_cast<std::size_t>(kMaxFramesPerRun))
    fail(ErrorKind::DataInvalid, "frames",
         std::to_string(count) + " frames exceed the limit of " + std::to_string(kMaxFramesPerRun) +
             " per run");
}

void checkFrameFinite(double frame, std::span<const Vec3> positions, std::span<const Vec3> normals,
                      std::size_t first_vertex) {
  auto finite = [](const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  for (size_t i = 0; i < positions.size(); ++i)
    if (!finite(positions[i]))
      fail(ErrorKind::DataInvalid, "frame " + frameText(frame),
           "the deformation of vertex " + std::to_string(first_vertex + i + 1) +
               " is not a finite number (the description's values are too extreme)");
  for (size_t i = 0; i < normals.size(); ++i)
    if (!finite(normals[i]))
      fail(ErrorKind::DataInvalid, "frame " + frameText(frame),
           "deformed normal " + std::to_string(i + 1) + " is not a finite number");
}

}  // namespace fcd
