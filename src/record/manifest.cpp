#include "record/manifest.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "record/frame_json.h"

namespace fcd {

using nlohmann::json;

bool Manifest::sameJob(const Manifest& o) const {
  return differenceFrom(o).empty();
}

std::string Manifest::differenceFrom(const Manifest& o) const {
  if (tool_version != o.tool_version)
    return "it was made by fcdeform " + tool_version + ", this is " + o.tool_version;
  if (mesh_name != o.mesh_name || mesh_checksum != o.mesh_checksum)
    return "its mesh is " + mesh_name + " (checksum " + mesh_checksum + "), this run's is " +
           o.mesh_name + " (checksum " + o.mesh_checksum + ")";
  if (animation_name != o.animation_name || animation_checksum != o.animation_checksum)
    return "its description is " + animation_name + " (checksum " + animation_checksum +
           "), this run's is " + o.animation_name + " (checksum " + o.animation_checksum + ")";
  for (const auto& [key, value] : o.options) {
    const auto it = options.find(key);
    const std::string theirs = it == options.end() ? "(none)" : it->second;
    if (theirs != value) return "its option " + key + " is " + theirs + ", this run's is " + value;
  }
  for (const auto& [key, value] : options)
    if (!o.options.count(key)) return "its option " + key + " is " + value + ", this run has none";
  return "";
}

const ManifestEntry* Manifest::find(double frame) const {
  const long long key = frameMillis(frame);  // the frames' own grid, as names are
  const auto it = std::lower_bound(
      frames.begin(), frames.end(), key,
      [](const ManifestEntry& e, long long k) { return frameMillis(e.frame) < k; });
  return it != frames.end() && frameMillis(it->frame) == key ? &*it : nullptr;
}

std::string manifestNameFor(const std::string& stem, const std::string& format) {
  return stem + "." + format + ".manifest.json";
}

namespace {

json entryJson(const ManifestEntry& e, bool with_frame) {
  json j;
  if (with_frame) j["frame"] = frameJson(e.frame);
  j["file"] = e.file;
  if (e.offset) j["offset"] = *e.offset;
  j["bytes"] = e.bytes;
  j["checksum"] = e.checksum;
  return j;
}

ManifestEntry entryFrom(const json& j, bool with_frame) {
  ManifestEntry e;
  if (with_frame) e.frame = frameFromJson(j.at("frame"));
  e.file = j.at("file").get<std::string>();
  if (j.contains("offset")) e.offset = j.at("offset").get<std::uint64_t>();
  e.bytes = j.at("bytes").get<std::uint64_t>();
  e.checksum = j.at("checksum").get<std::string>();
  return e;
}

}  // namespace

std::string manifestToJson(const Manifest& m) {
  json j;
  j["fcdeform_manifest"] = 1;
  j["tool_version"] = m.tool_version;
  j["checksum"] = "xxh64";
  j["mesh"] = {{"name", m.mesh_name}, {"checksum", m.mesh_checksum}};
  j["animation"] = {{"name", m.animation_name}, {"checksum", m.animation_checksum}};
  j["options"] = m.options;
  json frames = json::array();
  for (const ManifestEntry& e : m.frames) frames.push_back(entryJson(e, true));
  j["frames"] = std::move(frames);
  if (m.complete) j["complete"] = entryJson(*m.complete, false);
  return j.dump(2) + "\n";
}

Manifest parseManifest(const std::string& text, const std::string& label) {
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
    for (const json& e : j.at("frames")) m.frames.push_back(entryFrom(e, true));
    if (j.contains("complete")) m.complete = entryFrom(j.at("complete"), false);
    std::sort(m.frames.begin(), m.frames.end(),
              [](const ManifestEntry& a, const ManifestEntry& b) { return a.frame < b.frame; });
    return m;
  } catch (const std::exception& e) {
    fail(ErrorKind::DataInvalid, label, std::string("not a valid fcdeform manifest: ") + e.what());
  }
}

}  // namespace fcd
