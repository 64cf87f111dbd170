// Reading a mesh by path, through the registry.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "core/diagnostics.h"
#include "io/format.h"
#include "mesh/mesh.h"

namespace fcd {

// Reads |path| with the format named |format| (or the one its extension names) and checks the
// result. Throws fcd::Error: Usage for an unknown or unreadable format, InputMissing for a
// missing or unreadable file, DataInvalid for a bad mesh. The file is mapped (MappedFile in
// core/file_read.h) and an OBJ's pages are given back as the reader is done with them. With
// |checksum_hex|, also the XXH64 of the file's bytes (a job's identity), summed while reading.
Mesh loadMesh(const std::string& path, const std::string& format, const FormatRegistry& registry,
              Diagnostics& diag, std::string* checksum_hex = nullptr);

// Reads |bytes| (the file |label| names) with |f| and checks the result. Throws fcd::Error
// (DataInvalid) for a bad mesh, or for a file whose signature is another readable format's,
// with a message that names that format. |mapped| is set when |bytes| are a mapped file's
// (FormatDescriptor::read).
Mesh readMeshBytes(std::string_view bytes, const FormatDescriptor& f, const std::string& label,
                   const FormatRegistry& registry, Diagnostics& diag, const MappedBytes& mapped);

// The format a reader would use for |path| and |format|, or a Usage error.
const FormatDescriptor& inputFormatFor(const std::string& path, const std::string& format,
                                       const FormatRegistry& registry);

}  // namespace fcd
