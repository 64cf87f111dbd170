#include "io/mesh_input.h"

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

Mesh loadMesh(const std::string& path, const std::string& format, const FormatRegistry& registry,
              Diagnostics& diag) {
  const FormatDescriptor& f = inputFormatFor(path, format, registry);
  // The file is held in memory while a reader builds the mesh from it (docs/robustness.md).
  const std::string bytes = readFile(path, meshFileLimitBytes());
  Mesh mesh = f.read(bytes, path, diag);
  checkMesh(mesh, path);
  return mesh;
}

}  // namespace fcd
