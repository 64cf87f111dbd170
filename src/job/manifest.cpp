#include "job/manifest.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_read.h"
#include "io/atomic_file.h"

namespace fcd {

namespace fs = std::filesystem;
using nlohmann::json;

bool Manifest::sameJob(const Manifest& o) const {
  return tool_version == o.tool_version && mesh_name == o.mesh_name &&
         mesh_checksum == o.mesh_checksum && animation_name == o.animation_name &&
         animation_checksum == o.animation_checksum && options == o.options;
}

const ManifestEntry* Manifest::find(int frame) const {
  const auto it = std::lower_bound(frames.begin(), frames.end(), frame,
                                   [](const ManifestEntry& e, int f) { return e.frame < f; });
  return it != frames.end() && it->frame == frame ? &*it : nullptr;
}

std::string manifestPathFor(const std::string& out_dir, const std::string& stem) {
  return (fs::path(out_dir) / (stem + ".manifest.json")).string();
}

std::string manifestToJson(const Manifest& m) {
  json j;
  j["fcdeform_manifest"] = 1;
  j["tool_version"] = m.tool_version;
  j["checksum"] = "xxh64";
  j["mesh"] = {{"name", m.mesh_name}, {"checksum", m.mesh_checksum}};
  j["animation"] = {{"name", m.animation_name}, {"checksum", m.animation_checksum}};
  j["options"] = m.options;
  json frames = json::array();
  for (const ManifestEntry& e : m.frames)
    frames.push_back(
        {{"frame", e.frame}, {"file", e.file}, {"bytes", e.bytes}, {"checksum", e.checksum}});
  j["frames"] = std::move(frames);
  return j.dump(2) + "\n";
}

std::optional<Manifest> readManifest(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const std::string text = readFile(path, 1ull << 30);
  try {
    const json j = json::parse(text);
    if (j.value("fcdeform_manifest", 0) != 1) throw std::runtime_error("not a manifest");
    Manifest m;
    m.tool_version = j.at("tool_version").get<std::string>();
    m.mesh_name = j.at("mesh").at("name").get<std::string>();
    m.mesh_checksum = j.at("mesh").at("checksum").get<std::string>();
    m.animation_name = j.at("animation").at("name").get<std::string>();
    m.animation_checksum = j.at("animation").at("checksum").get<std::string>();
    m.options = j.at("options").get<std::map<std::string, std::string>>();
    for (const json& e : j.at("frames"))
      m.frames.push_back({e.at("frame").get<int>(), e.at("file").get<std::string>(),
                          e.at("bytes").get<std::uint64_t>(), e.at("checksum").get<std::string>()});
    std::sort(m.frames.begin(), m.frames.end(),
              [](const ManifestEntry& a, const ManifestEntry& b) { return a.frame < b.frame; });
    return m;
  } catch (const std::exception& e) {
    fail(ErrorKind::DataInvalid, path, std::string("not a valid fcdeform manifest: ") + e.what());
  }
}

FolderLock::FolderLock(const std::string& dir)
    : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
  if (fd_ < 0) fail(ErrorKind::CannotCreate, dir, std::strerror(errno));
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno != EINTR) {
      const int err = errno;
      ::close(fd_);
      fail(ErrorKind::IoError, dir, std::string("cannot lock: ") + std::strerror(err));
    }
  }
}

FolderLock::~FolderLock() {
  ::close(fd_);
}

std::optional<Manifest> readManifestOrNone(const std::string& path) {
  try {
    return readManifest(path);
  } catch (const Error&) {
    return std::nullopt;
  }
}

Manifest mergedManifest(const std::optional<Manifest>& old, const Manifest& run) {
  auto by_frame = [](const ManifestEntry& a, const ManifestEntry& b) { return a.frame < b.frame; };
  Manifest sorted_run = run;
  std::sort(sorted_run.frames.begin(), sorted_run.frames.end(), by_frame);
  Manifest merged = sorted_run;
  if (old && old->sameJob(run))
    for (const ManifestEntry& e : old->frames)
      if (!sorted_run.find(e.frame)) merged.frames.push_back(e);
  std::sort(merged.frames.begin(), merged.frames.end(), by_frame);
  return merged;
}

void mergeManifest(const std::string& path, const Manifest& run) {
  const std::string dir = fs::path(path).parent_path().string();
  FolderLock lock(dir.empty() ? "." : dir);
  writeFileAtomic(path, manifestToJson(mergedManifest(readManifestOrNone(path), run)));
}

}  // namespace fcd
