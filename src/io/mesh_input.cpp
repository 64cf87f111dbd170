#include "io/mesh_input.h"

#include <algorithm>
#include <cctype>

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

Mesh readMesh(const std::string& bytes, const FormatDescriptor& f, const std::string& label,
              const FormatRegistry& registry, Diagnostics& diag) {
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
  Mesh mesh = f.read(bytes, label, diag);
  checkMesh(mesh, label);
  return mesh;
}

Mesh loadMesh(const std::string& path, const std::string& format, const FormatRegistry& registry,
              Diagnostics& diag) {
  const FormatDescriptor& f = inputFormatFor(path, format, registry);
  // The file is held in memory while a reader builds the mesh from it (docs/robustness.md).
  const std::string bytes = readFile(path, meshFileLimitBytes());
  return readMesh(bytes, f, path, registry, diag);
}

}  // namespace fcd
