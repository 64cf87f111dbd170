// The OBJ parser behind readObj, with the size of its chunks exposed so that tests can cut a
// file at awkward places: the result never depends on it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/diagnostics.h"
#include "io/formats/obj/obj.h"
#include "mesh/mesh.h"

namespace fcd {

// About this many bytes of text per parallel task (cut at line starts).
inline constexpr std::size_t kObjChunkBytes = std::size_t{1} << 20;

// Reads and checks the OBJ |text| (without a byte-order mark), cut into chunks of about
// |chunk_bytes|. Throws fcd::Error (DataInvalid) with |label|:line for the first bad line.
// |release|, when set, is given each chunk once a pass is done with it.
Mesh parseObj(std::string_view text, const std::string& label, Diagnostics& diag,
              std::size_t chunk_bytes, const MappedBytes& mapped = {});

}  // namespace fcd
