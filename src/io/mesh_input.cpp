#include "io/mesh_input.h"

#include <algorithm>
#include <cctype>
#include <thread>

#include "core/checksum.h"
#include "core/error.h"
#include "core/file_read.h"
#include "fsys/path.h"
#include "io/mesh_limits.h"

namespace fcd {

const FormatDescriptor& inputFormatFor(const std::string& path, const std::string& format,
                                       const FormatRegistry& registry) {
  const FormatDescriptor* f = format.empty() ? registry.forPath(path) : registry.find(format);
  if (!f)
    fail(ErrorKind::Usage, path,
         format.empty()
             ? "unknown mesh format '." + extensionOf(path) + "' (see `fcdeform formats`)"
             : "unknown format '" + format + "' (see `fcdeform formats`)");
  if (!f->canRead()) fail(ErrorKind::Usage, path, "fcdeform cannot read " + f->name + " files");
  return *f;
}

Mesh readMeshBytes(std::string_view bytes, const FormatDescriptor& f, const std::string& label,
                   const FormatRegistry& registry, Diagnostics& diag, const MappedBytes& mapped) {
  // A file of another format would get the named reader's complaint about its first bytes,
  // which says nothing of what went wrong.
  const FormatDescriptor* other = registry.recognise(bytes);
  if (other && other != &f) {
    const std::string& name = other->title;
    const bool an = name == "OBJ" || name == "OFF" || name == "STL";  // said "an oh-bee-jay"
    const std::string what =
        "read as " + f.title + ", but it looks like " + (an ? "an " : "a ") + name + " file";
    if (!other->canRead())
      fail(ErrorKind::DataInvalid, label,
           what +
               ", which fcdeform writes but does not read (convert it to OBJ or PLY, e.g. "
               "with Blender or assimp)");
    fail(ErrorKind::DataInvalid, label,
         what + "; name it ." + other->extensions.front() + " or pass --input-format " +
             other->name);
  }
  Mesh mesh = f.read(bytes, label, diag, mapped);
  checkMesh(mesh, label);
  return mesh;
}

Mesh loadMesh(const std::string& path, const std::string& format, const FormatRegistry& registry,
              Diagnostics& diag, std::string* checksum_hex) {
  const FormatDescriptor& f = inputFormatFor(path, format, registry);
  const MappedFile file(path, meshFileLimitBytes());
  // The checksum on a thread of its own while the reader parses: summing the mapped bytes first
  // cost a job about a steady frame before reading began. It sums copies of the file's pieces,
  // so the parts the reader gives back cost it nothing. Joined before |file| is unmapped,
  // whatever the reader throws.
  std::jthread summer;
  if (checksum_hex) summer = std::jthread([&] { *checksum_hex = checksumHex(file); });
  const MappedBytes mapped{
      .copy = [&file](std::string_view part, char* out) { return file.copy(part, out); },
      .release = [&file](std::string_view part) { file.release(part); }};
  Mesh mesh = readMeshBytes(file.bytes(), f, path, registry, diag, mapped);
  if (summer.joinable()) summer.join();
  return mesh;
}

}  // namespace fcd
