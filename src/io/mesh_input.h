// Reading a mesh by path, through the registry.
#pragma once

#include <string>

#include "core/diagnostics.h"
#include "io/format.h"
#include "mesh/mesh.h"

namespace fcd {

// Reads |path| with the format named |format| (or the one its extension names) and checks the
// result. Throws fcd::Error: Usage for an unknown or unreadable format, InputMissing for a
// missing or unreadable file, DataInvalid for a bad mesh.
Mesh loadMesh(const std::string& path, const std::string& format, const FormatRegistry& registry,
              Diagnostics& diag);

// Reads |bytes| (the file |label| names) with |f| and checks the result. Throws fcd::Error
// (DataInvalid) for a bad mesh, or for a file whose signature is another readable format's,
// with a message that names that format.
Mesh readMesh(const std::string& bytes, const FormatDescriptor& f, const std::string& label,
              const FormatRegistry& registry, Diagnostics& diag);

// The format a reader would use for |path| and |format|, or a Usage error.
const FormatDescriptor& inputFormatFor(const std::string& path, const std::string& format,
                                       const FormatRegistry& registry);

}  // namespace fcd
